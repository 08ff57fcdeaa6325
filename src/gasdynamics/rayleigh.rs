//! Rayleigh flow: frictionless flow with heat addition in a constant-area duct, referred to the
//! sonic state `*` that enough heat brings it to (Shapiro 1953, vol. 1, ch. 7, Table 7.1 and
//! eqs. 7.8–7.13; Anderson, *Modern Compressible Flow*, 3rd ed., §3.8, eqs. 3.89–3.95):
//!
//! * `p/p* = (1+γ)/(1+γM²)`
//! * `T/T* = M²(1+γ)²/(1+γM²)²`
//! * `V/V* = ρ*/ρ = (1+γ)M²/(1+γM²)`
//! * `T0/T0* = (γ+1)M²(2 + (γ−1)M²)/(1+γM²)²`
//! * `p0/p0* = ((1+γ)/(1+γM²)) ((2 + (γ−1)M²)/(γ+1))^(γ/(γ−1))`
//!
//! The inverse M(T0/T0*) is the quadratic in M² of the T0 relation,
//! `(rγ² − γ² + 1) M⁴ + 2(rγ − γ − 1) M² + r = 0`, solved in the cancellation-free form on
//! either branch; the supersonic branch exists for `T0/T0* > (γ²−1)/γ²`.
//!
//! ```
//! // Anderson, Table A.3 (γ = 1.4): M = 0.5: T0/T0* = 0.6914, p/p* = 1.7778.
//! let r = arcc::gasdynamics::rayleigh(0.5, 1.4).unwrap();
//! assert!((r.t0_t0star - 0.691_4).abs() < 5e-5 && (r.p_pstar - 1.777_8).abs() < 5e-5);
//! ```

use super::error::{check_gamma, GasdynError};
use serde::Serialize;

/// The Rayleigh-flow ratios at one Mach number, relative to the sonic state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Rayleigh {
    /// Mach number M.
    pub mach: f64,
    /// p/p*.
    pub p_pstar: f64,
    /// T/T*.
    pub t_tstar: f64,
    /// T0/T0*: the stagnation temperature reached, over the one that chokes the duct.
    pub t0_t0star: f64,
    /// p0/p0*.
    pub p0_p0star: f64,
    /// V/V*.
    pub v_vstar: f64,
}

/// The Rayleigh ratios at `mach ≥ 0` for `gamma > 1`.
pub fn rayleigh(mach: f64, gamma: f64) -> Result<Rayleigh, GasdynError> {
    let g = check_gamma(gamma)?;
    if !(mach.is_finite() && mach >= 0.0) {
        return Err(GasdynError::OutOfRange {
            what: "mach (must be at least 0)",
            value: mach,
        });
    }
    let m2 = mach * mach;
    let one_gm2 = 1.0 + g * m2;
    let two_psi = 2.0 + (g - 1.0) * m2;
    let p_pstar = (1.0 + g) / one_gm2;
    Ok(Rayleigh {
        mach,
        p_pstar,
        t_tstar: m2 * p_pstar * p_pstar,
        t0_t0star: (g + 1.0) * m2 * two_psi / (one_gm2 * one_gm2),
        p0_p0star: p_pstar * (two_psi / (g + 1.0)).powf(g / (g - 1.0)),
        v_vstar: (1.0 + g) * m2 / one_gm2,
    })
}

/// The Mach number of `t0_t0star ∈ [0, 1]` on the subsonic or the supersonic branch (the
/// latter for `t0_t0star > (γ²−1)/γ²` only).
///
/// ```
/// let m = arcc::gasdynamics::rayleigh::mach_from_rayleigh_t0(0.691_4, 1.4, false).unwrap();
/// assert!((m - 0.5).abs() < 1e-4);
/// ```
pub fn mach_from_rayleigh_t0(
    t0_t0star: f64,
    gamma: f64,
    supersonic: bool,
) -> Result<f64, GasdynError> {
    let g = check_gamma(gamma)?;
    let r = t0_t0star;
    let low = if supersonic {
        (g * g - 1.0) / (g * g)
    } else {
        0.0
    };
    let in_range = if supersonic { r > low } else { r >= low };
    if !(r.is_finite() && in_range && r <= 1.0) {
        return Err(GasdynError::OutOfRange {
            what: "t0_t0star (must be in [0, 1]; above (γ²−1)/γ² when supersonic)",
            value: r,
        });
    }
    let a = r * g * g - (g * g - 1.0);
    let minus_b = 2.0 * (g + 1.0 - r * g);
    let root = (minus_b * minus_b - 4.0 * a * r).max(0.0).sqrt();
    // The smaller root 2c/(−b + √Δ) is the subsonic one; the product of the roots is c/a.
    let m2_sub = 2.0 * r / (minus_b + root);
    let m2 = if supersonic {
        (minus_b + root) / (2.0 * a)
    } else {
        m2_sub
    };
    Ok(m2.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sonic_and_round_trip() {
        let s = rayleigh(1.0, 1.4).unwrap();
        for x in [s.p_pstar, s.t_tstar, s.t0_t0star, s.p0_p0star, s.v_vstar] {
            assert!((x - 1.0).abs() < 1e-15);
        }
        for &(m, sup) in &[
            (0.0, false),
            (0.05, false),
            (0.7, false),
            (1.5, true),
            (20.0, true),
        ] {
            let r = rayleigh(m, 1.3).unwrap().t0_t0star;
            let back = mach_from_rayleigh_t0(r, 1.3, sup).unwrap();
            assert!((back - m).abs() < 1e-9 * m.max(1.0), "{m} {back}");
        }
        assert!(mach_from_rayleigh_t0(0.3, 1.4, true).is_err());
        assert!(mach_from_rayleigh_t0(1.1, 1.4, false).is_err());
    }
}
