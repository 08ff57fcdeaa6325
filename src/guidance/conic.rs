//! Two-body relations the orbit phases use: the in-plane polar state, the velocity a conic
//! requires at a radius, the speed for a given apoapsis, and the time to the apoapsis.
//! Central gravity only (GM of WGS-84); J2 and drag are left to the closed loop.

use crate::dynamics::earth::GM_M3_S2;
use nalgebra::Vector3;

/// Radius, radial and horizontal inertial speed: the state in the instantaneous orbit plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanarState {
    /// Distance from the Earth's centre (m).
    pub r_m: f64,
    /// Radial velocity, outward positive (m/s).
    pub v_r_m_s: f64,
    /// Horizontal (transverse) inertial velocity (m/s), never negative.
    pub v_t_m_s: f64,
}

impl PlanarState {
    /// From ECI position and velocity.
    pub fn from_eci(r: &Vector3<f64>, v: &Vector3<f64>) -> Self {
        let r_m = r.norm();
        let v_r = v.dot(r) / r_m;
        let v_t = (v.norm_squared() - v_r * v_r).max(0.0).sqrt();
        Self {
            r_m,
            v_r_m_s: v_r,
            v_t_m_s: v_t,
        }
    }

    /// Specific orbital energy (J/kg).
    pub fn energy_j_kg(&self) -> f64 {
        0.5 * (self.v_r_m_s * self.v_r_m_s + self.v_t_m_s * self.v_t_m_s) - GM_M3_S2 / self.r_m
    }

    /// Time until the apoapsis (s); 0 past it or on an open orbit.
    pub fn time_to_apoapsis_s(&self) -> f64 {
        let mu = GM_M3_S2;
        let eps = self.energy_j_kg();
        if eps >= 0.0 || self.v_r_m_s <= 0.0 {
            return 0.0;
        }
        let a = -mu / (2.0 * eps);
        let h = self.r_m * self.v_t_m_s;
        let e = (1.0 - h * h / (mu * a)).max(0.0).sqrt();
        if e < 1e-9 {
            return 0.0;
        }
        // Eccentric anomaly from r = a(1 − e cos E) and r·v_r = e √(μa) sin E (Vallado §2.2).
        let cos_e = (1.0 - self.r_m / a) / e;
        let sin_e = self.r_m * self.v_r_m_s / (e * (mu * a).sqrt());
        let big_e = sin_e.atan2(cos_e);
        let mean = big_e - e * big_e.sin();
        let n = (mu / (a * a * a)).sqrt();
        ((std::f64::consts::PI - mean) / n).max(0.0)
    }
}

/// The radial and horizontal velocity of the conic with apsis radii `r_p_m` ≤ `r_a_m` at
/// radius `r_m`, on its ascending (`ascending` true, v_r ≥ 0) or descending side. When `r_m`
/// lies outside [r_p, r_a] the nearer apsis moves to `r_m`, so the answer always exists.
pub fn required_velocity(r_m: f64, r_p_m: f64, r_a_m: f64, ascending: bool) -> (f64, f64) {
    let mu = GM_M3_S2;
    let r_a = r_a_m.max(r_m);
    let r_p = r_p_m.min(r_m);
    let h = (2.0 * mu * r_a * r_p / (r_a + r_p)).sqrt();
    let v_t = h / r_m;
    let v2 = 2.0 * (mu / r_m - mu / (r_a + r_p));
    let v_r = (v2 - v_t * v_t).max(0.0).sqrt();
    (if ascending { v_r } else { -v_r }, v_t)
}

/// The horizontal speed that, with the radial speed kept, puts the apoapsis at `r_a_m`
/// (vis-viva and the angular momentum of the conic through the point). None when the radial
/// speed alone already carries the vehicle beyond `r_a_m` or `r_a_m` is below `r_m`.
pub fn horizontal_speed_for_apoapsis(s: &PlanarState, r_a_m: f64) -> Option<f64> {
    let mu = GM_M3_S2;
    let (r, vr2) = (s.r_m, s.v_r_m_s * s.v_r_m_s);
    if r_a_m <= r {
        return None;
    }
    // v_r²(r_a + r_p) + 2μ r_a r_p / r² = 2μ (r_a + r_p)/r − 2μ, linear in r_p.
    let den = vr2 + 2.0 * mu * (r_a_m - r) / (r * r);
    let num = 2.0 * mu * (r_a_m - r) / r - vr2 * r_a_m;
    let r_p = num / den;
    if r_p <= 0.0 {
        return None;
    }
    let h = (2.0 * mu * r_a_m * r_p / (r_a_m + r_p)).sqrt();
    Some(h / r)
}
