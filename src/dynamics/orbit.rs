//! Osculating orbital elements from an inertial state (Vallado, 4th ed., algorithm 9).

use super::earth::{EQUATORIAL_RADIUS_M, GM_M3_S2};
use nalgebra::Vector3;

/// Apoapsis altitude reported for an open (parabolic or hyperbolic) orbit (m): a finite
/// sentinel, so that no downstream input receives an infinity.
pub const OPEN_ORBIT_APOAPSIS_M: f64 = 1.0e15;

/// Osculating elements of a two-body orbit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Elements {
    /// Semi-major axis (m); negative for a hyperbola.
    pub semi_major_axis_m: f64,
    /// Eccentricity.
    pub eccentricity: f64,
    /// Inclination (rad).
    pub inclination_rad: f64,
    /// Right ascension of the ascending node (rad), in [0, 2π).
    pub raan_rad: f64,
    /// Periapsis altitude above the equatorial radius (m).
    pub periapsis_altitude_m: f64,
    /// Apoapsis altitude above the equatorial radius (m), or [`OPEN_ORBIT_APOAPSIS_M`].
    pub apoapsis_altitude_m: f64,
    /// Specific orbital energy v²/2 − μ/r (J/kg).
    pub specific_energy_j_kg: f64,
    /// Specific angular momentum |r × v| (m²/s).
    pub angular_momentum_m2_s: f64,
}

/// Elements of the state (r, v) in an Earth-centred inertial frame.
pub fn elements(r: &Vector3<f64>, v: &Vector3<f64>) -> Elements {
    let mu = GM_M3_S2;
    let rn = r.norm();
    let h = r.cross(v);
    let hn = h.norm();
    let energy = 0.5 * v.norm_squared() - mu / rn;
    let e_vec = v.cross(&h) / mu - r / rn;
    let e = e_vec.norm();
    let a = -mu / (2.0 * energy);
    let p = hn * hn / mu;
    let rp = p / (1.0 + e);
    let apo = if e < 1.0 {
        a * (1.0 + e) - EQUATORIAL_RADIUS_M
    } else {
        OPEN_ORBIT_APOAPSIS_M
    };
    let inclination_rad = if hn > 0.0 {
        (h.z / hn).clamp(-1.0, 1.0).acos()
    } else {
        0.0
    };
    let raan = (h.x).atan2(-h.y).rem_euclid(std::f64::consts::TAU);
    Elements {
        semi_major_axis_m: a,
        eccentricity: e,
        inclination_rad,
        raan_rad: raan,
        periapsis_altitude_m: rp - EQUATORIAL_RADIUS_M,
        apoapsis_altitude_m: apo,
        specific_energy_j_kg: energy,
        angular_momentum_m2_s: hn,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circular_equatorial_orbit() {
        let r0 = EQUATORIAL_RADIUS_M + 400e3;
        let v0 = (GM_M3_S2 / r0).sqrt();
        let el = elements(&Vector3::new(r0, 0.0, 0.0), &Vector3::new(0.0, v0, 0.0));
        assert!(el.eccentricity < 1e-12);
        assert!((el.periapsis_altitude_m - 400e3).abs() < 1e-6);
        assert!((el.apoapsis_altitude_m - 400e3).abs() < 1e-6);
        assert!(el.inclination_rad.abs() < 1e-12);
    }
}
