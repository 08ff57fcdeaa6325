//! The Prandtl–Meyer function of a perfect gas: the angle through which a sonic flow must turn,
//! expanding isentropically, to reach the Mach number M.
//!
//! * `ν(M) = sqrt((γ+1)/(γ−1)) atan sqrt((γ−1)(M²−1)/(γ+1)) − atan sqrt(M²−1)` (NACA Report
//!   1135 eq. 171; Anderson, *Modern Compressible Flow*, 3rd ed., eq. 4.44).
//! * Its supremum as M → ∞: `ν_max = (π/2)(sqrt((γ+1)/(γ−1)) − 1)` (130.45° for γ = 1.4).
//! * The inverse `M(ν)` by Brent's method on `[1, M_hi]`, `M_hi` doubled until it brackets.
//!
//! ```
//! use arcc::gasdynamics::prandtl_meyer;
//! // NACA 1135, Table II: ν(2) = 26.380° for γ = 1.4.
//! assert!((prandtl_meyer::prandtl_meyer_rad(2.0, 1.4).to_degrees() - 26.379_8).abs() < 1e-4);
//! ```

use super::error::{check_gamma, GasdynError};
use crate::numerics::brent;
use std::f64::consts::FRAC_PI_2;

/// Root-finder iterations allowed for M(ν): Brent needs about 10; the limit only catches a
/// broken bracket.
const MAX_ITERATIONS: usize = 200;
/// The largest Mach number searched by the inverse; ν(1e12) lies within 1e-11 rad of ν_max.
const MACH_SEARCH_MAX: f64 = 1e12;

/// The Prandtl–Meyer angle ν(M) (rad) for `mach ≥ 1` and `gamma > 1` (NACA 1135 eq. 171).
/// Below `M = 1` it is 0 (the function starts at the sonic state).
#[inline]
pub fn prandtl_meyer_rad(mach: f64, gamma: f64) -> f64 {
    let m = mach.max(1.0);
    let r = (gamma + 1.0) / (gamma - 1.0);
    let s = (m * m - 1.0).sqrt();
    r.sqrt() * (s / r.sqrt()).atan() - s.atan()
}

/// The supremum of ν (rad) as M → ∞, `(π/2)(sqrt((γ+1)/(γ−1)) − 1)`: the largest turn of a
/// sonic flow into vacuum.
#[inline]
pub fn prandtl_meyer_max_rad(gamma: f64) -> f64 {
    FRAC_PI_2 * (((gamma + 1.0) / (gamma - 1.0)).sqrt() - 1.0)
}

/// The Mach number (≥ 1) of the Prandtl–Meyer angle `nu_rad`, `0 ≤ ν < ν_max`.
///
/// ```
/// let m = arcc::gasdynamics::mach_from_prandtl_meyer(26.379_8f64.to_radians(), 1.4).unwrap();
/// assert!((m - 2.0).abs() < 1e-5);
/// ```
pub fn mach_from_prandtl_meyer(nu_rad: f64, gamma: f64) -> Result<f64, GasdynError> {
    let g = check_gamma(gamma)?;
    if !(nu_rad.is_finite() && nu_rad >= 0.0 && nu_rad < prandtl_meyer_max_rad(g)) {
        return Err(GasdynError::OutOfRange {
            what: "nu_rad (must be in [0, nu_max))",
            value: nu_rad,
        });
    }
    if nu_rad == 0.0 {
        return Ok(1.0);
    }
    let mut hi = 2.0;
    while prandtl_meyer_rad(hi, g) < nu_rad {
        if hi >= MACH_SEARCH_MAX {
            return Err(GasdynError::OutOfRange {
                what: "nu_rad (too close to nu_max: M beyond 1e12)",
                value: nu_rad,
            });
        }
        hi *= 2.0;
    }
    let f = |m: f64| prandtl_meyer_rad(m, g) - nu_rad;
    Ok(brent(f, 1.0, hi, 0.0, MAX_ITERATIONS)?.x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_limits() {
        for &m in &[1.001, 1.5, 3.0, 10.0, 100.0] {
            let back = mach_from_prandtl_meyer(prandtl_meyer_rad(m, 1.25), 1.25).unwrap();
            // dν/dM → 0 at M = 1 and as M → ∞: allow a few ulps of ν over the slope.
            assert!((back / m - 1.0).abs() < 1e-10, "{m} {back}");
        }
        assert!((prandtl_meyer_max_rad(1.4).to_degrees() - 130.454).abs() < 1e-3);
        assert!(mach_from_prandtl_meyer(-0.1, 1.4).is_err());
        assert!(mach_from_prandtl_meyer(prandtl_meyer_max_rad(1.4), 1.4).is_err());
    }
}
