//! The normal shock wave in a perfect gas (Rankine–Hugoniot), upstream Mach number `M1 ≥ 1`.
//!
//! NACA Report 1135 (1953), eqs. 93–100 (Anderson, *Modern Compressible Flow*, 3rd ed.,
//! eqs. 3.51, 3.53, 3.57, 3.59 and 8.80):
//!
//! * `M2² = ((γ−1)M1² + 2) / (2γM1² − (γ−1))` (NACA 1135 eq. 96)
//! * `p2/p1 = (2γM1² − (γ−1)) / (γ+1)` (eq. 93)
//! * `ρ2/ρ1 = (γ+1)M1² / ((γ−1)M1² + 2)` (eq. 94)
//! * `T2/T1 = (p2/p1) / (ρ2/ρ1)` (eq. 95, the equation of state)
//! * `p02/p01 = [(γ+1)M1²/((γ−1)M1²+2)]^(γ/(γ−1)) [(γ+1)/(2γM1²−(γ−1))]^(1/(γ−1))` (eq. 99)
//! * the Rayleigh pitot formula, `p02/p1 = [(γ+1)²M1²/(4γM1²−2(γ−1))]^(γ/(γ−1))
//!   (1−γ+2γM1²)/(γ+1)` (eq. 100)
//!
//! ```
//! // NACA 1135, Table II: M1 = 2, γ = 1.4: M2 = 0.57735, p02/p01 = 0.72087.
//! let s = arcc::gasdynamics::normal_shock(2.0, 1.4).unwrap();
//! assert!((s.mach2 - 0.577_35).abs() < 5e-6 && (s.p02_p01 - 0.720_87).abs() < 5e-6);
//! ```

use super::error::{check_gamma, check_mach, GasdynError};
use serde::Serialize;

/// The jump across a normal shock: downstream (2) over upstream (1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NormalShock {
    /// Downstream Mach number M2 (≤ 1).
    pub mach2: f64,
    /// Static pressure ratio p2/p1.
    pub p2_p1: f64,
    /// Static temperature ratio T2/T1.
    pub t2_t1: f64,
    /// Density ratio ρ2/ρ1 (= V1/V2).
    pub rho2_rho1: f64,
    /// Stagnation pressure ratio p02/p01 (≤ 1: the loss).
    pub p02_p01: f64,
    /// Pitot pressure over upstream static pressure, p02/p1 (Rayleigh pitot formula).
    pub p02_p1: f64,
}

/// The normal shock of upstream Mach number `mach1 ≥ 1` for `gamma > 1`. `M1 < 1` is an error
/// (an expansion shock would destroy entropy); `M1 = 1` gives the identity (a Mach wave).
pub fn normal_shock(mach1: f64, gamma: f64) -> Result<NormalShock, GasdynError> {
    let g = check_gamma(gamma)?;
    let m = check_mach("mach1 (must be at least 1)", mach1, 1.0)?;
    Ok(from_normal_mach_sq(m * m, g, rayleigh_pitot_p02_p1(m, g)))
}

/// The normal-shock ratios for the square of the upstream normal Mach number `mn1_sq ≥ 1`,
/// with the pitot ratio supplied (the oblique shock has its own).
pub(crate) fn from_normal_mach_sq(mn1_sq: f64, g: f64, p02_p1: f64) -> NormalShock {
    let m2 = mn1_sq;
    let p2_p1 = (2.0 * g * m2 - (g - 1.0)) / (g + 1.0);
    let rho2_rho1 = (g + 1.0) * m2 / ((g - 1.0) * m2 + 2.0);
    let mach2_sq = ((g - 1.0) * m2 + 2.0) / (2.0 * g * m2 - (g - 1.0));
    let p02_p01 = rho2_rho1.powf(g / (g - 1.0))
        * ((g + 1.0) / (2.0 * g * m2 - (g - 1.0))).powf(1.0 / (g - 1.0));
    NormalShock {
        mach2: mach2_sq.sqrt(),
        p2_p1,
        t2_t1: p2_p1 / rho2_rho1,
        rho2_rho1,
        p02_p01,
        p02_p1,
    }
}

/// Pitot (stagnation behind a normal shock) over upstream static pressure, by the Rayleigh
/// pitot formula (NACA 1135 eq. 100), for `mach ≥ 1`:
/// `[(γ+1)²M²/(4γM² − 2(γ−1))]^(γ/(γ−1)) (1 − γ + 2γM²)/(γ+1)`.
///
/// ```
/// // NACA 1135, Table II: M1 = 2, γ = 1.4: p02/p1 = 5.6404.
/// let r = arcc::gasdynamics::normal_shock::rayleigh_pitot_p02_p1(2.0, 1.4);
/// assert!((r - 5.640_4).abs() < 5e-5);
/// ```
#[inline]
pub fn rayleigh_pitot_p02_p1(mach: f64, gamma: f64) -> f64 {
    let m2 = mach * mach;
    let g = gamma;
    let a = ((g + 1.0).powi(2) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0))).powf(g / (g - 1.0));
    a * (1.0 - g + 2.0 * g * m2) / (g + 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gasdynamics::isentropic;

    #[test]
    fn sonic_is_identity() {
        let s = normal_shock(1.0, 1.4).unwrap();
        for r in [s.mach2, s.p2_p1, s.t2_t1, s.rho2_rho1, s.p02_p01] {
            assert!((r - 1.0).abs() < 1e-15);
        }
        // At M = 1 the pitot pressure is the isentropic stagnation pressure.
        assert!((s.p02_p1 - isentropic::p0_p(1.0, 1.4)).abs() < 1e-14);
        assert!(normal_shock(0.9, 1.4).is_err());
    }

    #[test]
    fn pitot_is_stagnation_of_downstream_state() {
        // p02/p1 = (p2/p1) (p0/p)(M2): two routes, one number.
        for &m in &[1.2, 2.0, 7.0, 20.0] {
            let s = normal_shock(m, 1.3).unwrap();
            let other = s.p2_p1 * isentropic::p0_p(s.mach2, 1.3);
            assert!((s.p02_p1 / other - 1.0).abs() < 1e-13, "{m}");
        }
    }
}
