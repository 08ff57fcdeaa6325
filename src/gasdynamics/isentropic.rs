//! Isentropic flow of a perfect gas of constant ratio of specific heats γ.
//!
//! With `ψ = 1 + (γ−1)/2 M²` (NACA Report 1135, *Equations, Tables, and Charts for Compressible
//! Flow*, 1953, eqs. 43–45 and 80; Anderson, *Modern Compressible Flow*, 3rd ed., eqs.
//! 3.28–3.31 and 5.20):
//!
//! * `T0/T = ψ` (NACA 1135 eq. 43)
//! * `p0/p = ψ^(γ/(γ−1))` (eq. 44)
//! * `ρ0/ρ = ψ^(1/(γ−1))` (eq. 45)
//! * `A/A* = (1/M) [2ψ/(γ+1)]^((γ+1)/(2(γ−1)))` (eq. 80)
//! * the Mach angle `μ = asin(1/M)` (NACA 1135 eq. 1; Anderson eq. 4.1)
//! * the mass-flow parameter `ṁ √(R T0) / (p0 A) = √γ M ψ^(−(γ+1)/(2(γ−1)))`, with `R` the
//!   specific gas constant (J/(kg·K)) (Anderson eq. 5.21 rearranged; Shapiro 1953 eq. 4.17).
//!
//! The inverses `M(A/A*)` on either branch and `M(p0/p)` close the family.
//!
//! ```
//! use arcc::gasdynamics::isentropic;
//! // NACA 1135, Table I: M = 2, γ = 1.4: p/p0 = 0.12780, A/A* = 1.6875.
//! assert!((1.0 / isentropic::p0_p(2.0, 1.4) - 0.127_80).abs() < 5e-6);
//! assert!((isentropic::area_ratio(2.0, 1.4) - 1.687_5).abs() < 5e-5);
//! ```

use super::error::{check_gamma, check_mach, GasdynError};
use crate::numerics::brent;
use serde::Serialize;

/// Root-finder iterations allowed for `M(A/A*)`: Brent needs about 10 on this smooth,
/// monotone function; the limit only catches a broken bracket.
const MAX_ITERATIONS: usize = 200;

/// Stagnation over static temperature, `T0/T = 1 + (γ−1)/2 M²` (NACA 1135 eq. 43).
#[inline]
pub fn t0_t(mach: f64, gamma: f64) -> f64 {
    1.0 + 0.5 * (gamma - 1.0) * mach * mach
}

/// Stagnation over static pressure, `p0/p = (T0/T)^(γ/(γ−1))` (NACA 1135 eq. 44).
#[inline]
pub fn p0_p(mach: f64, gamma: f64) -> f64 {
    t0_t(mach, gamma).powf(gamma / (gamma - 1.0))
}

/// Stagnation over static density, `ρ0/ρ = (T0/T)^(1/(γ−1))` (NACA 1135 eq. 45).
#[inline]
pub fn rho0_rho(mach: f64, gamma: f64) -> f64 {
    t0_t(mach, gamma).powf(1.0 / (gamma - 1.0))
}

/// Stream-tube area over its sonic (throat) area,
/// `A/A* = (1/M) [(2/(γ+1)) (1 + (γ−1)/2 M²)]^((γ+1)/(2(γ−1)))` (NACA 1135 eq. 80);
/// infinite at `M = 0`.
#[inline]
pub fn area_ratio(mach: f64, gamma: f64) -> f64 {
    let g = gamma;
    (1.0 / mach) * ((2.0 / (g + 1.0)) * t0_t(mach, g)).powf((g + 1.0) / (2.0 * (g - 1.0)))
}

/// The mass-flow parameter `ṁ √(R T0) / (p0 A) = √γ M (T0/T)^(−(γ+1)/(2(γ−1)))`
/// (dimensionless), where ṁ is the mass flow (kg/s) through the area A (m²), p0 and T0 the
/// stagnation pressure (Pa) and temperature (K), and R the specific gas constant of the gas
/// (J/(kg·K), the molar constant over the molar mass). Its maximum, at `M = 1`, is the
/// choked flow: 0.684 731 for γ = 1.4.
#[inline]
pub fn mass_flux_parameter(mach: f64, gamma: f64) -> f64 {
    let g = gamma;
    g.sqrt() * mach * t0_t(mach, g).powf(-(g + 1.0) / (2.0 * (g - 1.0)))
}

/// The Mach number of the area ratio `A/A* ≥ 1`, on the supersonic branch (`supersonic`,
/// `M ≥ 1`) or the subsonic one (`M ≤ 1`), by Brent's method on `ln(A/A*)` to the last ulps.
///
/// ```
/// let m = arcc::gasdynamics::isentropic::mach_from_area_ratio(1.6875, 1.4, true).unwrap();
/// assert!((m - 2.0).abs() < 1e-4);
/// ```
pub fn mach_from_area_ratio(
    area_ratio_value: f64,
    gamma: f64,
    supersonic: bool,
) -> Result<f64, GasdynError> {
    let g = check_gamma(gamma)?;
    let r = check_mach("area_ratio (must be at least 1)", area_ratio_value, 1.0)?;
    if r == 1.0 {
        return Ok(1.0);
    }
    let ln_r = r.ln();
    let f = |m: f64| area_ratio(m, g).ln() - ln_r;
    let (lo, hi) = if supersonic {
        // A/A* grows without bound with M: double until it passes r.
        let mut hi = 2.0;
        while area_ratio(hi, g) < r && hi < 1e150 {
            hi *= 2.0;
        }
        (1.0, hi)
    } else {
        // For M ≤ 1 the bracket [2/(γ+1)]ψ is at least 2/(γ+1), so A/A* ≥ c/M with
        // c = (2/(γ+1))^((γ+1)/(2(γ−1))): M = c/r has A/A* ≥ r.
        let c = (2.0 / (g + 1.0)).powf((g + 1.0) / (2.0 * (g - 1.0)));
        (c / r, 1.0)
    };
    Ok(brent(f, lo, hi, 0.0, MAX_ITERATIONS)?.x)
}

/// The Mach number of the stagnation-to-static pressure ratio `p0/p ≥ 1`,
/// `M = sqrt((2/(γ−1)) ((p0/p)^((γ−1)/γ) − 1))` (NACA 1135 eq. 44 inverted).
/// The difference cancels at low M: the relative error grows as ε/M² (2e-11 at M = 0.01).
///
/// ```
/// let m = arcc::gasdynamics::isentropic::mach_from_p0_p(7.824_4, 1.4).unwrap();
/// assert!((m - 2.0).abs() < 1e-5);
/// ```
pub fn mach_from_p0_p(p0_p_value: f64, gamma: f64) -> Result<f64, GasdynError> {
    let g = check_gamma(gamma)?;
    let r = check_mach("p0_p (must be at least 1)", p0_p_value, 1.0)?;
    let e = (g - 1.0) / g;
    Ok(((2.0 / (g - 1.0)) * (r.powf(e) - 1.0)).sqrt())
}

/// The isentropic ratios at one Mach number: the row of a compressible-flow table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Isentropic {
    /// Mach number M.
    pub mach: f64,
    /// Stagnation over static temperature, T0/T.
    pub t0_t: f64,
    /// Stagnation over static pressure, p0/p.
    pub p0_p: f64,
    /// Stagnation over static density, ρ0/ρ.
    pub rho0_rho: f64,
    /// Area over sonic area, A/A*.
    pub area_ratio: f64,
    /// Mach angle μ = asin(1/M), rad; NaN for M < 1, where there is no Mach wave.
    pub mach_angle_rad: f64,
}

impl Isentropic {
    /// The row at `mach ≥ 0` for the ratio of specific heats `gamma > 1`.
    ///
    /// ```
    /// let s = arcc::gasdynamics::Isentropic::at(2.0, 1.4);
    /// assert!((s.mach_angle_rad.to_degrees() - 30.0).abs() < 1e-12);
    /// ```
    pub fn at(mach: f64, gamma: f64) -> Self {
        Isentropic {
            mach,
            t0_t: t0_t(mach, gamma),
            p0_p: p0_p(mach, gamma),
            rho0_rho: rho0_rho(mach, gamma),
            area_ratio: area_ratio(mach, gamma),
            mach_angle_rad: if mach >= 1.0 {
                (1.0 / mach).asin()
            } else {
                f64::NAN
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverses_round_trip() {
        for &m in &[0.01, 0.3, 0.99, 1.0, 1.01, 2.0, 5.0, 25.0] {
            let r = area_ratio(m, 1.3);
            let back = mach_from_area_ratio(r, 1.3, m >= 1.0).unwrap();
            // Brent to tol = 0 stops within 4 ulps of M; near M = 1 the area ratio is flat
            // (d ln(A/A*)/dM = 0), so an ulp of A/A* moves M by about sqrt(ε).
            let tol = if (m - 1.0f64).abs() < 0.05 {
                1e-7
            } else {
                1e-13
            };
            assert!((back - m).abs() <= tol * m, "{m} {back}");
            let back = mach_from_p0_p(p0_p(m, 1.3), 1.3).unwrap();
            assert!((back - m).abs() <= 1e-12 * m.max(1.0), "{m} {back}");
        }
    }

    #[test]
    fn choked_mass_flux() {
        // √γ (2/(γ+1))^((γ+1)/(2(γ−1))) = 0.684 731 for γ = 1.4 (Anderson eq. 5.21).
        assert!((mass_flux_parameter(1.0, 1.4) - 0.684_731).abs() < 1e-6);
    }

    #[test]
    fn domain_errors() {
        assert!(mach_from_area_ratio(0.9, 1.4, true).is_err());
        assert!(mach_from_area_ratio(2.0, 1.0, true).is_err());
        assert!(mach_from_p0_p(0.5, 1.4).is_err());
    }
}
