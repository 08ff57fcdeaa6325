//! The local frames of the vertical-plane flight model: the horizontal direction of flight,
//! the geodetic up, and the body and wind axes built from pitch and flight-path angle.

use super::earth::{ecef_to_eci, ecef_to_geodetic, eci_to_ecef, enu_axes, rotation_vector, Geodetic};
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
    /// Flight-path angle of the Earth-relative velocity (rad).
    pub flight_path_angle_rad: f64,
    /// Heading of the Earth-relative velocity from north, clockwise (rad), in [0, 2π).
    pub heading_rad: f64,
}

/// Below this horizontal speed (m/s) the heading is taken from `heading_hint_rad`.
const MIN_HORIZONTAL_SPEED_M_S: f64 = 1e-6;

impl LocalFrame {
    /// The frame at inertial position `r` and velocity `v`, Earth rotation angle `theta_g`.
    pub fn at(r: &Vector3<f64>, v: &Vector3<f64>, theta_g: f64, heading_hint_rad: f64) -> Self {
        let geodetic = ecef_to_geodetic(&eci_to_ecef(r, theta_g));
        let [e, n, u] = enu_axes(geodetic.latitude_rad, geodetic.longitude_rad);
        let (east, north, up) = (
            ecef_to_eci(&e, theta_g),
            ecef_to_eci(&n, theta_g),
            ecef_to_eci(&u, theta_g),
        );
        let velocity_rel = v - rotation_vector().cross(r);
        let vu = velocity_rel.dot(&up);
        let vh_vec = velocity_rel - up * vu;
        let vh = vh_vec.norm();
        let (horizontal, heading_rad) = if vh > MIN_HORIZONTAL_SPEED_M_S {
            let h = vh_vec / vh;
            (h, h.dot(&east).atan2(h.dot(&north)).rem_euclid(std::f64::consts::TAU))
        } else {
            let (s, c) = heading_hint_rad.sin_cos();
            (north * c + east * s, heading_hint_rad.rem_euclid(std::f64::consts::TAU))
        };
        Self {
            geodetic,
            up,
            north,
            east,
            horizontal,
            velocity_rel,
            speed_m_s: velocity_rel.norm(),
            flight_path_angle_rad: vu.atan2(vh),
            heading_rad,
        }
    }

    /// Body x (forward) at pitch `theta` above the local horizontal.
    pub fn body_x(&self, theta_rad: f64) -> Vector3<f64> {
        let (s, c) = theta_rad.sin_cos();
        self.horizontal * c + self.up * s
    }

    /// Body z (toward the upper side) at pitch `theta`.
    pub fn body_z(&self, theta_rad: f64) -> Vector3<f64> {
        let (s, c) = theta_rad.sin_cos();
        self.up * c - self.horizontal * s
    }

    /// Lift direction: normal to the Earth-relative velocity, in the pitch plane, upward.
    pub fn lift_axis(&self) -> Vector3<f64> {
        let (s, c) = self.flight_path_angle_rad.sin_cos();
        self.up * c - self.horizontal * s
    }

    /// Drag direction: along the Earth-relative velocity (drag acts opposite).
    pub fn velocity_axis(&self) -> Vector3<f64> {
        let (s, c) = self.flight_path_angle_rad.sin_cos();
        self.horizontal * c + self.up * s
    }
}
