//! The plane oblique shock in a perfect gas: the wave angle β of a flow deflection θ at
//! upstream Mach number M1, on the weak or the strong branch, and the jump across it.
//!
//! * θ–β–M: `tan θ = 2 cot β (M1² sin²β − 1) / (M1²(γ + cos 2β) + 2)` (Anderson, *Modern
//!   Compressible Flow*, 3rd ed., eq. 4.17; NACA Report 1135 eq. 139 in the form of its cubic
//!   in sin²β, eq. 150). β is found by Brent's method on this relation, on the bracket
//!   `[μ, β_max]` (weak) or `[β_max, π/2]` (strong), where θ(β) is monotone; to the last ulps
//!   of β (|Δβ| ≤ 1e-15 rad) except near θ_max, where dθ/dβ → 0 makes β itself ill-conditioned
//!   (an ulp of θ moves β by about 1e-8 at the detachment point, for any method).
//! * Detachment: `sin²β_max = (1/(γM1²)) [(γ+1)M1²/4 − 1 + sqrt((γ+1)((γ+1)M1⁴/16
//!   + (γ−1)M1²/2 + 1))]` (NACA 1135 eq. 168), and θ_max = θ(β_max).
//! * The jump: the normal shock (NACA 1135 eqs. 93–99) of the normal Mach number
//!   `M_n1 = M1 sin β`; downstream `M2 = M_n2 / sin(β − θ)` (Anderson eqs. 4.7–4.12).
//! * θ = 0 gives the Mach wave `β = μ = asin(1/M1)` (weak) or the normal shock (strong).
//!
//! ```
//! use arcc::gasdynamics::{oblique_shock, ShockBranch};
//! // NACA 1135, Chart 2: M1 = 2, θ = 10°, γ = 1.4: β = 39.31°, p2/p1 = 1.7066.
//! let s = oblique_shock(2.0, 10f64.to_radians(), 1.4, ShockBranch::Weak).unwrap();
//! assert!((s.beta_rad.to_degrees() - 39.314).abs() < 1e-3);
//! assert!((s.p2_p1 - 1.706_6).abs() < 1e-4);
//! ```

use super::error::{check_gamma, check_mach, GasdynError};
use super::normal_shock::from_normal_mach_sq;
use crate::numerics::brent;
use serde::Serialize;
use std::f64::consts::FRAC_PI_2;

/// Root-finder iterations allowed for β: about 10 are needed; the limit only catches a
/// broken bracket.
const MAX_ITERATIONS: usize = 200;

/// Which of the two oblique shocks of the same deflection.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum ShockBranch {
    /// The weak shock (smaller β, usually supersonic downstream): the one nature picks on a
    /// wedge or a ramp unless the downstream pressure forces the other.
    Weak,
    /// The strong shock (larger β, subsonic downstream).
    Strong,
}

/// The state behind an oblique shock: downstream (2) over upstream (1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ObliqueShock {
    /// Wave angle β from the upstream flow direction, rad.
    pub beta_rad: f64,
    /// Downstream Mach number M2.
    pub mach2: f64,
    /// Static pressure ratio p2/p1.
    pub p2_p1: f64,
    /// Static temperature ratio T2/T1.
    pub t2_t1: f64,
    /// Density ratio ρ2/ρ1.
    pub rho2_rho1: f64,
    /// Stagnation pressure ratio p02/p01.
    pub p02_p01: f64,
    /// Upstream Mach number normal to the wave, M1 sin β.
    pub mach_n1: f64,
    /// Downstream Mach number normal to the wave, M2 sin(β − θ).
    pub mach_n2: f64,
}

/// The deflection θ (rad) of an oblique shock of wave angle `beta_rad` at `mach1`
/// (Anderson eq. 4.17), for `μ ≤ β ≤ π/2`; zero at both ends, negative below the Mach angle.
#[inline]
pub fn theta_from_beta(mach1: f64, beta_rad: f64, gamma: f64) -> f64 {
    let m2 = mach1 * mach1;
    let (s, c) = beta_rad.sin_cos();
    let num = 2.0 * (c / s) * (m2 * s * s - 1.0);
    let den = m2 * (gamma + (2.0 * beta_rad).cos()) + 2.0;
    (num / den).atan()
}

/// The detachment point at `mach1 ≥ 1`: `(θ_max, β at θ_max)`, rad (NACA 1135 eq. 168).
/// A deflection beyond θ_max has no attached shock. `(0, π/2)` at `M1 = 1`.
///
/// ```
/// // NACA 1135, Chart 2: θ_max = 22.97° at M1 = 2, γ = 1.4.
/// let (t, _) = arcc::gasdynamics::oblique_shock::theta_max(2.0, 1.4);
/// assert!((t.to_degrees() - 22.97).abs() < 5e-3);
/// ```
pub fn theta_max(mach1: f64, gamma: f64) -> (f64, f64) {
    let g = gamma;
    let m2 = mach1 * mach1;
    let root = ((g + 1.0) * ((g + 1.0) * m2 * m2 / 16.0 + 0.5 * (g - 1.0) * m2 + 1.0)).sqrt();
    let sin2 = ((0.25 * (g + 1.0) * m2 - 1.0 + root) / (g * m2)).clamp(0.0, 1.0);
    let beta = sin2.sqrt().asin();
    (theta_from_beta(mach1, beta, g).max(0.0), beta)
}

/// The oblique shock that turns a flow of `mach1 ≥ 1` by `theta_rad ≥ 0` toward itself, on
/// `branch`. Beyond θ_max the answer is [`GasdynError::Detached`].
pub fn oblique_shock(
    mach1: f64,
    theta_rad: f64,
    gamma: f64,
    branch: ShockBranch,
) -> Result<ObliqueShock, GasdynError> {
    let g = check_gamma(gamma)?;
    let m1 = check_mach("mach1 (must be at least 1)", mach1, 1.0)?;
    if !(theta_rad.is_finite() && theta_rad >= 0.0) {
        return Err(GasdynError::OutOfRange {
            what: "theta_rad (must be at least 0; an expansion is Prandtl-Meyer)",
            value: theta_rad,
        });
    }
    let (t_max, b_max) = theta_max(m1, g);
    if theta_rad > t_max {
        return Err(GasdynError::Detached {
            theta_max_rad: t_max,
        });
    }
    let mu = (1.0 / m1).asin();
    let beta = if theta_rad == 0.0 {
        match branch {
            ShockBranch::Weak => mu,
            ShockBranch::Strong => FRAC_PI_2,
        }
    } else {
        let f = |b: f64| theta_from_beta(m1, b, g) - theta_rad;
        let (lo, hi) = match branch {
            ShockBranch::Weak => (mu, b_max),
            ShockBranch::Strong => (b_max, FRAC_PI_2),
        };
        let (f_lo, f_hi) = (f(lo), f(hi));
        if f_lo == 0.0 || (f_lo > 0.0) == (f_hi > 0.0) {
            // Within rounding of an end: θ at θ_max, or so small that β is the end itself.
            if f_lo.abs() <= f_hi.abs() {
                lo
            } else {
                hi
            }
        } else {
            brent(f, lo, hi, 0.0, MAX_ITERATIONS)?.x
        }
    };
    let mach_n1 = m1 * beta.sin();
    // The Mach wave has M_n1 = 1 exactly; rounding of sin(asin(1/M)) must not make it an
    // expansion shock.
    let mn1_sq = if theta_rad == 0.0 && branch == ShockBranch::Weak {
        1.0
    } else {
        (mach_n1 * mach_n1).max(1.0)
    };
    let n = from_normal_mach_sq(mn1_sq, g, f64::NAN);
    Ok(ObliqueShock {
        beta_rad: beta,
        mach2: n.mach2 / (beta - theta_rad).sin(),
        p2_p1: n.p2_p1,
        t2_t1: n.t2_t1,
        rho2_rho1: n.rho2_rho1,
        p02_p01: n.p02_p01,
        mach_n1: mn1_sq.sqrt(),
        mach_n2: n.mach2,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_deflection_limits() {
        let w = oblique_shock(3.0, 0.0, 1.4, ShockBranch::Weak).unwrap();
        assert!((w.beta_rad - (1.0f64 / 3.0).asin()).abs() < 1e-15);
        assert!((w.mach2 - 3.0).abs() < 1e-12 && w.p2_p1 == 1.0);
        let s = oblique_shock(3.0, 0.0, 1.4, ShockBranch::Strong).unwrap();
        let n = crate::gasdynamics::normal_shock(3.0, 1.4).unwrap();
        assert!((s.p2_p1 / n.p2_p1 - 1.0).abs() < 1e-14 && (s.mach2 - n.mach2).abs() < 1e-14);
    }

    #[test]
    fn detachment_and_branches() {
        let (t, b) = theta_max(2.0, 1.4);
        assert!(matches!(
            oblique_shock(2.0, t + 1e-6, 1.4, ShockBranch::Weak),
            Err(GasdynError::Detached { theta_max_rad }) if theta_max_rad == t
        ));
        let w = oblique_shock(2.0, 0.9 * t, 1.4, ShockBranch::Weak).unwrap();
        let s = oblique_shock(2.0, 0.9 * t, 1.4, ShockBranch::Strong).unwrap();
        assert!(w.beta_rad < b && s.beta_rad > b && s.mach2 < 1.0 && w.mach2 > 1.0);
        // At θ_max itself both branches meet.
        let w = oblique_shock(2.0, t, 1.4, ShockBranch::Weak).unwrap();
        assert!((w.beta_rad - b).abs() < 1e-7);
        assert!(oblique_shock(1.0, 0.01, 1.4, ShockBranch::Weak).is_err());
    }
}
