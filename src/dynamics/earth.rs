//! The WGS-84 Earth: constants, Earth rotation, geodetic coordinates and local frames.
//!
//! Constants from NIMA TR8350.2, *Department of Defense World Geodetic System 1984*, 3rd ed.
//! (2000), Table 3.1 (defining parameters) and Table 3.3 (J2 from the EGM96 C̄20).

use nalgebra::Vector3;

/// Semi-major axis a (m).
pub const EQUATORIAL_RADIUS_M: f64 = 6_378_137.0;
/// Flattening f.
pub const FLATTENING: f64 = 1.0 / 298.257_223_563;
/// First eccentricity squared e² = f(2 − f).
pub const ECCENTRICITY_SQ: f64 = FLATTENING * (2.0 - FLATTENING);
/// Earth's gravitational constant GM (m³/s²), including the atmosphere.
pub const GM_M3_S2: f64 = 3.986_004_418e14;
/// Nominal mean angular velocity ω (rad/s).
pub const ROTATION_RATE_RAD_S: f64 = 7.292_115e-5;
/// Second zonal harmonic J2 = −√5 C̄20, C̄20 = −0.484166774985e-3 (EGM96).
pub const J2: f64 = 1.082_629_821_313_3e-3;
/// Mean radius R1 = (2a + b)/3 (m), used for great-circle downrange.
pub const MEAN_RADIUS_M: f64 = 6_371_008.771_4;

/// Geodetic coordinates on WGS-84.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geodetic {
    /// Geodetic latitude (rad).
    pub latitude_rad: f64,
    /// Longitude (rad), east positive, in (−π, π].
    pub longitude_rad: f64,
    /// Height above the ellipsoid (m).
    pub altitude_m: f64,
}

/// Earth-fixed (ECEF) position of a geodetic point.
pub fn geodetic_to_ecef(g: &Geodetic) -> Vector3<f64> {
    let (sl, cl) = g.latitude_rad.sin_cos();
    let (so, co) = g.longitude_rad.sin_cos();
    let n = EQUATORIAL_RADIUS_M / (1.0 - ECCENTRICITY_SQ * sl * sl).sqrt();
    Vector3::new(
        (n + g.altitude_m) * cl * co,
        (n + g.altitude_m) * cl * so,
        (n * (1.0 - ECCENTRICITY_SQ) + g.altitude_m) * sl,
    )
}

/// Geodetic coordinates of an ECEF position with the sines and cosines of latitude and
/// longitude, by Bowring's method (Bowring 1976, *Survey Review* 23(181)) iterated twice on the
/// reduced latitude: sub-millimetre from the surface to GEO heights, with no trigonometric
/// call but the two `atan2` of the angles themselves.
pub fn ecef_to_geodetic_full(p: &Vector3<f64>) -> (Geodetic, [f64; 4]) {
    let a = EQUATORIAL_RADIUS_M;
    let b = a * (1.0 - FLATTENING);
    let ep2 = (a * a - b * b) / (b * b);
    let rho = p.x.hypot(p.y);
    let (so, co) = if rho > 1e-9 {
        (p.y / rho, p.x / rho)
    } else {
        (0.0, 1.0)
    };
    let unit = |y: f64, x: f64| {
        let r = y.hypot(x);
        (y / r, x / r)
    };
    let (mut su, mut cu) = unit(p.z * a, rho * b);
    let (mut sl, mut cl) = (0.0, 1.0);
    for _ in 0..2 {
        (sl, cl) = unit(
            p.z + ep2 * b * su * su * su,
            rho - ECCENTRICITY_SQ * a * cu * cu * cu,
        );
        (su, cu) = unit((1.0 - FLATTENING) * sl, cl);
    }
    let h = rho * cl + p.z * sl - a * (1.0 - ECCENTRICITY_SQ * sl * sl).sqrt();
    let g = Geodetic {
        latitude_rad: sl.atan2(cl),
        longitude_rad: so.atan2(co),
        altitude_m: h,
    };
    (g, [sl, cl, so, co])
}

/// Geodetic coordinates of an ECEF position (see [`ecef_to_geodetic_full`]).
pub fn ecef_to_geodetic(p: &Vector3<f64>) -> Geodetic {
    ecef_to_geodetic_full(p).0
}

/// East, north and up unit vectors from the sines and cosines of latitude and longitude.
pub fn enu_axes_from(sl: f64, cl: f64, so: f64, co: f64) -> [Vector3<f64>; 3] {
    [
        Vector3::new(-so, co, 0.0),
        Vector3::new(-sl * co, -sl * so, cl),
        Vector3::new(cl * co, cl * so, sl),
    ]
}

/// The local east, north and up (geodetic normal) unit vectors, in ECEF.
pub fn enu_axes(latitude_rad: f64, longitude_rad: f64) -> [Vector3<f64>; 3] {
    let (sl, cl) = latitude_rad.sin_cos();
    let (so, co) = longitude_rad.sin_cos();
    enu_axes_from(sl, cl, so, co)
}

/// Rotates an ECEF vector into the inertial frame at Earth rotation angle `theta_rad`
/// (the inertial frame coincides with ECEF at time 0).
pub fn ecef_to_eci(v: &Vector3<f64>, theta_rad: f64) -> Vector3<f64> {
    let (s, c) = theta_rad.sin_cos();
    Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

/// Rotates an inertial vector into ECEF at Earth rotation angle `theta_rad`.
pub fn eci_to_ecef(v: &Vector3<f64>, theta_rad: f64) -> Vector3<f64> {
    ecef_to_eci(v, -theta_rad)
}

/// The Earth's rotation vector ω ẑ (rad/s), the same in both frames.
pub fn rotation_vector() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, ROTATION_RATE_RAD_S)
}

/// Great-circle distance (m) between two points on the mean sphere (haversine).
pub fn great_circle_m(lat1: f64, lon1: f64, lat2: f64, lon2: f64) -> f64 {
    let dlat = lat2 - lat1;
    let dlon = lon2 - lon1;
    let a = (dlat / 2.0).sin().powi(2) + lat1.cos() * lat2.cos() * (dlon / 2.0).sin().powi(2);
    2.0 * MEAN_RADIUS_M * a.sqrt().min(1.0).asin()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geodetic_round_trip_is_sub_millimetre() {
        for &(lat, lon, h) in &[
            (0.0, 0.0, 0.0),
            (0.53, 2.28, 1.0e4),
            (-1.2, -0.4, 4.0e5),
            (1.55, 0.1, 35.0e6),
        ] {
            let g = Geodetic {
                latitude_rad: lat,
                longitude_rad: lon,
                altitude_m: h,
            };
            let back = ecef_to_geodetic(&geodetic_to_ecef(&g));
            assert!((back.latitude_rad - lat).abs() < 1e-10, "{lat} {back:?}");
            assert!((back.altitude_m - h).abs() < 1e-3, "{h} {back:?}");
        }
    }

    #[test]
    fn enu_is_orthonormal_and_up_is_outward() {
        let [e, n, u] = enu_axes(0.5, 1.0);
        assert!((e.cross(&n) - u).norm() < 1e-15);
        let p = geodetic_to_ecef(&Geodetic {
            latitude_rad: 0.5,
            longitude_rad: 1.0,
            altitude_m: 0.0,
        });
        assert!(p.dot(&u) > 0.0);
    }
}
