//! Gravity: point mass plus the J2 zonal term (Vallado, *Fundamentals of Astrodynamics and
//! Applications*, 4th ed., eq. 8-33 in Cartesian form).

use super::earth::{EQUATORIAL_RADIUS_M, GM_M3_S2, J2};
use nalgebra::Vector3;

/// Gravitational acceleration (m/s²) at position `r` (m, Earth-centred, z along the spin axis;
/// valid in ECI and ECEF alike because the J2 field is axisymmetric).
#[inline]
pub fn acceleration(r: &Vector3<f64>, j2_enabled: bool) -> Vector3<f64> {
    let r2 = r.norm_squared();
    let rn = r2.sqrt();
    let k = -GM_M3_S2 / (r2 * rn);
    let mut a = r * k;
    if j2_enabled {
        let zr2 = r.z * r.z / r2;
        let f = 1.5 * J2 * (EQUATORIAL_RADIUS_M * EQUATORIAL_RADIUS_M) / r2;
        a.x += k * r.x * f * (1.0 - 5.0 * zr2);
        a.y += k * r.y * f * (1.0 - 5.0 * zr2);
        a.z += k * r.z * f * (3.0 - 5.0 * zr2);
    }
    a
}

/// Specific potential energy (J/kg) of the same field, for energy checks.
pub fn potential(r: &Vector3<f64>, j2_enabled: bool) -> f64 {
    let rn = r.norm();
    let mut u = -GM_M3_S2 / rn;
    if j2_enabled {
        let s2 = (r.z / rn).powi(2);
        u += GM_M3_S2 / rn * J2 * (EQUATORIAL_RADIUS_M / rn).powi(2) * 0.5 * (3.0 * s2 - 1.0);
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn j2_field_is_the_gradient_of_its_potential() {
        let r = Vector3::new(5.1e6, -3.2e6, 2.7e6);
        let a = acceleration(&r, true);
        let d = 1.0;
        for i in 0..3 {
            let mut p = r;
            let mut m = r;
            p[i] += d;
            m[i] -= d;
            let g = -(potential(&p, true) - potential(&m, true)) / (2.0 * d);
            assert!((g - a[i]).abs() < 1e-7 * a.norm(), "{i}: {g} vs {}", a[i]);
        }
    }
}
