//! The runway: the line along the start heading, laid on the ellipsoid at the runway height
//! (the tangent-plane point projected down along the normal), with the ground reaction, wheel
//! friction, the nose-gear and tail-strike pitch limits, and liftoff.
//!
//! On the ground the Coriolis acceleration (2ωv, under 0.02 m/s² at 130 m/s, mostly lateral)
//! is neglected; the centrifugal term is in the effective gravity.

use super::earth::{
    ecef_to_eci, ecef_to_geodetic_full, enu_axes, enu_axes_from, geodetic_to_ecef, rotation_vector,
    Geodetic,
};
use super::gravity;
use super::params::VehicleInputs;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The runway's tangent frame, fixed to the Earth.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Runway {
    /// ECEF position of the start of the roll (m).
    pub origin_ecef: Vector3<f64>,
    /// ECEF unit vector along the runway heading.
    pub along_ecef: Vector3<f64>,
    /// ECEF geodetic up at the origin.
    pub up_ecef: Vector3<f64>,
    /// Heading of the runway from north (rad).
    pub heading_rad: f64,
    /// Runway height above the ellipsoid (m).
    pub altitude_m: f64,
    /// Effective gravity (gravity plus centrifugal) along −up (m/s²).
    pub gravity_m_s2: f64,
}

impl Runway {
    /// The runway starting at `at`, pointing along `heading_rad`.
    pub fn new(at: &Geodetic, heading_rad: f64, j2_enabled: bool) -> Self {
        let origin_ecef = geodetic_to_ecef(at);
        let [e, n, u] = enu_axes(at.latitude_rad, at.longitude_rad);
        let (s, c) = heading_rad.sin_cos();
        let w = rotation_vector();
        let g_eff =
            gravity::acceleration(&origin_ecef, j2_enabled) - w.cross(&w.cross(&origin_ecef));
        Self {
            origin_ecef,
            along_ecef: n * c + e * s,
            up_ecef: u,
            heading_rad,
            altitude_m: at.altitude_m,
            gravity_m_s2: -g_eff.dot(&u),
        }
    }

    /// Inertial position and velocity of a point `s_m` along the runway rolling at `v_m_s`,
    /// at Earth rotation angle `theta_g`.
    pub fn to_inertial(&self, s_m: f64, v_m_s: f64, theta_g: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (mut g, [sl, cl, so, co]) =
            ecef_to_geodetic_full(&(self.origin_ecef + self.along_ecef * s_m));
        g.altitude_m = self.altitude_m;
        let p = geodetic_to_ecef(&g);
        let [_, _, up] = enu_axes_from(sl, cl, so, co);
        let along = (self.along_ecef - up * self.along_ecef.dot(&up)).normalize();
        let v_ecef = along * v_m_s + rotation_vector().cross(&p);
        (ecef_to_eci(&p, theta_g), ecef_to_eci(&v_ecef, theta_g))
    }
}

/// The forces of the ground roll at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundForces {
    /// Net force along the runway (N).
    pub along_n: f64,
    /// Ground reaction, upward (N); negative means the vehicle would lift off.
    pub normal_n: f64,
    /// Upward non-gravitational force other than the ground (lift + thrust) (N).
    pub vertical_n: f64,
}

/// Forces on the vehicle rolling at `v_m_s` with pitch `theta_rad` and mass `m_kg`.
pub fn forces(
    runway: &Runway,
    u: &VehicleInputs,
    theta_rad: f64,
    v_m_s: f64,
    m_kg: f64,
    friction: f64,
) -> GroundForces {
    let (s, c) = theta_rad.sin_cos();
    let thrust_h = u.thrust_axial_n * c - u.thrust_normal_n * s;
    let vertical = u.thrust_axial_n * s + u.thrust_normal_n * c + u.lift_n;
    let normal = m_kg * runway.gravity_m_s2 - vertical;
    let drive = thrust_h - u.drag_n;
    let rolling = friction * normal.max(0.0);
    let along = if v_m_s > 0.0 {
        drive - rolling
    } else if drive.abs() <= rolling {
        0.0 // static friction holds the vehicle
    } else {
        drive - rolling * drive.signum()
    };
    GroundForces {
        along_n: along,
        normal_n: normal,
        vertical_n: vertical,
    }
}
