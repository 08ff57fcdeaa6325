//! The guidance's inputs (navigation and engine data, named like the FMU variables), its
//! commands, and the flight phases.

use super::params::GuidanceError;
use serde::{Deserialize, Serialize};

/// The flight phases, numbered as the `phase` output (docs/interfaces.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Phase {
    /// 0: full throttle on the runway, nose held down.
    TakeoffRoll,
    /// 1: the nose comes up to the rotation pitch until lift-off.
    Rotation,
    /// 2: climb-out at a set flight-path angle until the q target is met.
    Climb,
    /// 3: acceleration along the constant-dynamic-pressure line.
    ConstantQ,
    /// 4: pull-up into rocket flight.
    Transition,
    /// 5: closed-loop exoatmospheric steering to the transfer orbit.
    RocketAscent,
    /// 6: unpowered coast to the apoapsis.
    Coast,
    /// 7: the burn onto the target orbit.
    Insertion,
    /// 8: on the target orbit; `mission_complete`.
    Done,
}

impl Phase {
    /// The integer of the `phase` output.
    pub fn number(self) -> i32 {
        self as i32
    }

    /// A short name for logs and plots.
    pub fn name(self) -> &'static str {
        match self {
            Phase::TakeoffRoll => "takeoff roll",
            Phase::Rotation => "rotation",
            Phase::Climb => "climb",
            Phase::ConstantQ => "constant-q acceleration",
            Phase::Transition => "transition",
            Phase::RocketAscent => "rocket ascent",
            Phase::Coast => "coast",
            Phase::Insertion => "insertion",
            Phase::Done => "done",
        }
    }
}

/// What guidance reads each step; field names are the FMU input names.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GuidanceInputs {
    /// Geodetic altitude (m).
    pub altitude_m: f64,
    /// Earth-relative speed (m/s).
    pub speed_m_s: f64,
    /// Flight-path angle of the Earth-relative velocity (rad).
    pub flight_path_angle_rad: f64,
    /// Pitch above the local horizontal (rad).
    pub pitch_rad: f64,
    /// Inertial pitch rate (rad/s).
    pub pitch_rate_rad_s: f64,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure (Pa).
    pub dynamic_pressure_pa: f64,
    /// Ambient temperature (K), for the density scale height.
    pub ambient_temperature_k: f64,
    /// Vehicle mass (kg).
    pub mass_kg: f64,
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
    /// Engine specific impulse (s).
    pub specific_impulse_s: f64,
    /// Engine thrust along body x (N).
    pub thrust_axial_n: f64,
    /// Engine air mass flow (kg/s).
    pub air_flow_kg_s: f64,
    /// Engine force along body z, upward (N): an ARCC's external-nozzle ramp pressure, which
    /// the flight-path law counts with the lift.
    #[serde(default)]
    pub thrust_normal_n: f64,
    /// The engine's lowest running throttle (0: no floor); no command falls inside
    /// (0, min_throttle) ([`super::floor`]).
    pub min_throttle: f64,
    /// Osculating periapsis altitude above the equatorial radius (m).
    pub periapsis_altitude_m: f64,
    /// Lowest altitude above the equatorial radius over one J2 revolution (m), from
    /// vehicle_dynamics; the periapsis target means this one ([`super::phases::Context`]).
    pub j2_periapsis_altitude_m: f64,
}

impl GuidanceInputs {
    /// Sets the input called `name` (the FMU input name; booleans are nonzero = true).
    pub fn set_by_name(&mut self, name: &str, value: f64) -> Result<(), GuidanceError> {
        let slot = match name {
            "altitude_m" => &mut self.altitude_m,
            "speed_m_s" => &mut self.speed_m_s,
            "flight_path_angle_rad" => &mut self.flight_path_angle_rad,
            "pitch_rad" => &mut self.pitch_rad,
            "pitch_rate_rad_s" => &mut self.pitch_rate_rad_s,
            "mach" => &mut self.mach,
            "dynamic_pressure_pa" => &mut self.dynamic_pressure_pa,
            "ambient_temperature_k" => &mut self.ambient_temperature_k,
            "mass_kg" => &mut self.mass_kg,
            "position_eci_x_m" => &mut self.position_eci_x_m,
            "position_eci_y_m" => &mut self.position_eci_y_m,
            "position_eci_z_m" => &mut self.position_eci_z_m,
            "velocity_eci_x_m_s" => &mut self.velocity_eci_x_m_s,
            "velocity_eci_y_m_s" => &mut self.velocity_eci_y_m_s,
            "velocity_eci_z_m_s" => &mut self.velocity_eci_z_m_s,
            "specific_impulse_s" => &mut self.specific_impulse_s,
            "thrust_axial_n" => &mut self.thrust_axial_n,
            "air_flow_kg_s" => &mut self.air_flow_kg_s,
            "thrust_normal_n" => &mut self.thrust_normal_n,
            "min_throttle" => &mut self.min_throttle,
            "periapsis_altitude_m" => &mut self.periapsis_altitude_m,
            "j2_periapsis_altitude_m" => &mut self.j2_periapsis_altitude_m,
            "on_ground" => {
                self.on_ground = value != 0.0;
                return Ok(());
            }
            _ => return Err(GuidanceError::UnknownInput(name.to_string())),
        };
        *slot = value;
        Ok(())
    }

    /// Rejects NaN or infinite inputs, naming the first one.
    pub fn validate(&self) -> Result<(), GuidanceError> {
        let fields = [
            ("altitude_m", self.altitude_m),
            ("speed_m_s", self.speed_m_s),
            ("flight_path_angle_rad", self.flight_path_angle_rad),
            ("pitch_rad", self.pitch_rad),
            ("pitch_rate_rad_s", self.pitch_rate_rad_s),
            ("mach", self.mach),
            ("dynamic_pressure_pa", self.dynamic_pressure_pa),
            ("ambient_temperature_k", self.ambient_temperature_k),
            ("mass_kg", self.mass_kg),
            ("position_eci_x_m", self.position_eci_x_m),
            ("position_eci_y_m", self.position_eci_y_m),
            ("position_eci_z_m", self.position_eci_z_m),
            ("velocity_eci_x_m_s", self.velocity_eci_x_m_s),
            ("velocity_eci_y_m_s", self.velocity_eci_y_m_s),
            ("velocity_eci_z_m_s", self.velocity_eci_z_m_s),
            ("specific_impulse_s", self.specific_impulse_s),
            ("thrust_axial_n", self.thrust_axial_n),
            ("air_flow_kg_s", self.air_flow_kg_s),
            ("thrust_normal_n", self.thrust_normal_n),
            ("min_throttle", self.min_throttle),
            ("periapsis_altitude_m", self.periapsis_altitude_m),
            ("j2_periapsis_altitude_m", self.j2_periapsis_altitude_m),
        ];
        if !(0.0..1.0).contains(&self.min_throttle) {
            return Err(GuidanceError::Input {
                name: "min_throttle",
                value: self.min_throttle,
            });
        }
        match fields.iter().find(|(_, v)| !v.is_finite()) {
            Some(&(name, value)) => Err(GuidanceError::Input { name, value }),
            None => Ok(()),
        }
    }
}

/// The commands guidance holds over the next step; field names are the FMU output names.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GuidanceOutputs {
    /// Engine throttle, 0–1.
    pub throttle: f64,
    /// Rocket mixture ratio (O/F).
    pub mixture_ratio: f64,
    /// Elevon deflection (rad), sign as `elevon_moment_m3_rad` says.
    pub elevon_rad: f64,
    /// Reaction-control pitching moment, nose-up positive (N·m).
    pub control_moment_nm: f64,
    /// The pitch the attitude loop is tracking (rad).
    pub pitch_command_rad: f64,
    /// The flight phase.
    pub phase: Phase,
    /// The target orbit is reached.
    pub mission_complete: bool,
    /// Overall equivalence ratio of the engine's duct air with all its hydrogen.
    pub duct_equivalence_ratio: f64,
}
