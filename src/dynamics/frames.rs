//! The local frames of the vertical-plane flight model: the horizontal direction of flight,
//! the geodetic up, and the body and wind axes built from pitch and flight-path angle.

use super::earth::{
    ecef_to_eci, ecef_to_geodetic_full, eci_to_ecef, enu_axes_from, rotation_vector, Geodetic,
};
use nalgebra::Vector3;

/// The local frame at an inertial state, all vectors in ECI.
#[derive(Clone, Copy, Debug)]
pub struct LocalFrame {
    /// Geodetic coordinates of the point.
    pub geodetic: Geodetic,
    /// Geodetic up (unit).
    pub up: Vector3<f64>,
    /// Local north (unit).
    pub north: Vector3<f64>,
    /// Local east (unit).
    pub east: Vector3<f64>,
    /// Horizontal unit vector of the pitch plane (along the Earth-relative velocity).
    pub horizontal: Vector3<f64>,
    /// Earth-relative velocity (m/s).
    pub velocity_rel: Vector3<f64>,
    /// Earth-relative speed (m/s).
    pub speed_m_s: f64,
    /// Sine of the flight-path angle.
    pub sin_gamma: f64,
    /// Cosine of the flight-path angle.
    pub cos_gamma: f64,
    heading_hint_rad: f64,
    horizontal_known: bool,
}

/// Below this horizontal speed (m/s) the heading is taken from `heading_hint_rad`.
const MIN_HORIZONTAL_SPEED_M_S: f64 = 1e-6;

impl LocalFrame {
    /// The frame at inertial position `r` and velocity `v`, Earth rotation angle `theta_g`.
    pub fn at(r: &Vector3<f64>, v: &Vector3<f64>, theta_g: f64, heading_hint_rad: f64) -> Self {
        let (geodetic, [sl, cl, so, co]) = ecef_to_geodetic_full(&eci_to_ecef(r, theta_g));
        let [e, n, u] = enu_axes_from(sl, cl, so, co);
        let (east, north, up) = (
            ecef_to_eci(&e, theta_g),
            ecef_to_eci(&n, theta_g),
            ecef_to_eci(&u, theta_g),
        );
        let velocity_rel = v - rotation_vector().cross(r);
        let vu = velocity_rel.dot(&up);
        let vh_vec = velocity_rel - up * vu;
        let vh = vh_vec.norm();
        let horizontal_known = vh > MIN_HORIZONTAL_SPEED_M_S;
        let horizontal = if horizontal_known {
            vh_vec / vh
        } else {
            let (s, c) = heading_hint_rad.sin_cos();
            north * c + east * s
        };
        let speed = velocity_rel.norm();
        let (sin_gamma, cos_gamma) = if speed > 0.0 {
            (vu / speed, vh / speed)
        } else {
            (0.0, 1.0)
        };
        Self {
            geodetic,
            up,
            north,
            east,
            horizontal,
            velocity_rel,
            speed_m_s: speed,
            sin_gamma,
            cos_gamma,
            heading_hint_rad,
            horizontal_known,
        }
    }

    /// Flight-path angle of the Earth-relative velocity (rad).
    pub fn flight_path_angle_rad(&self) -> f64 {
        self.sin_gamma.atan2(self.cos_gamma)
    }

    /// Heading of the Earth-relative velocity from north, clockwise (rad), in [0, 2π); the
    /// hint when the horizontal speed vanishes.
    pub fn heading_rad(&self) -> f64 {
        let h = if self.horizontal_known {
            self.horizontal
                .dot(&self.east)
                .atan2(self.horizontal.dot(&self.north))
        } else {
            self.heading_hint_rad
        };
        h.rem_euclid(std::f64::consts::TAU)
    }

    /// Body x and body z at pitch `theta` (one `sin_cos` for both).
    pub fn body_axes(&self, theta_rad: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (s, c) = theta_rad.sin_cos();
        (
            self.horizontal * c + self.up * s,
            self.up * c - self.horizontal * s,
        )
    }

    /// Lift direction: normal to the Earth-relative velocity, in the pitch plane, upward.
    pub fn lift_axis(&self) -> Vector3<f64> {
        self.up * self.cos_gamma - self.horizontal * self.sin_gamma
    }

    /// Drag direction: along the Earth-relative velocity (drag acts opposite).
    pub fn velocity_axis(&self) -> Vector3<f64> {
        self.horizontal * self.cos_gamma + self.up * self.sin_gamma
    }

    /// The sum of thrust (body axes) and lift and drag (wind axes) at pitch `theta` (N).
    pub fn applied_force(&self, theta_rad: f64, u: &super::params::VehicleInputs) -> Vector3<f64> {
        let (x, z) = self.body_axes(theta_rad);
        x * u.thrust_axial_n + z * u.thrust_normal_n + self.lift_axis() * u.lift_n
            - self.velocity_axis() * u.drag_n
    }
}
