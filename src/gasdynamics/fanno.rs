//! Fanno flow: adiabatic flow with wall friction in a constant-area duct, referred to the
//! sonic (choked) state `*` that the same flow reaches after the length L* (Shapiro 1953,
//! vol. 1, ch. 6, Table 6.1 and eqs. 6.10–6.16; Anderson, *Modern Compressible Flow*, 3rd ed.,
//! §3.9, eqs. 3.101–3.107). With `ψ = 1 + (γ−1)/2 M²`:
//!
//! * `T/T* = (γ+1)/(2ψ)`
//! * `p/p* = (1/M) sqrt((γ+1)/(2ψ))`
//! * `ρ/ρ* = V*/V = (1/M) sqrt(2ψ/(γ+1))`
//! * `p0/p0* = (1/M) (2ψ/(γ+1))^((γ+1)/(2(γ−1)))` (numerically A/A* of isentropic flow)
//! * `4f L*/D = (1 − M²)/(γM²) + ((γ+1)/(2γ)) ln((γ+1)M²/(2ψ))`, f the Fanning friction
//!   coefficient and D the hydraulic diameter.
//!
//! The inverse M(4fL*/D) is found by Brent's method on either branch. On the supersonic one
//! 4fL*/D is bounded: `((γ+1)/(2γ)) ln((γ+1)/(γ−1)) − 1/γ` as M → ∞ (0.8215 for γ = 1.4).
//!
//! ```
//! // Anderson, Table A.4 (γ = 1.4): M = 0.5: 4fL*/D = 1.0691, p/p* = 2.1381.
//! let f = arcc::gasdynamics::fanno(0.5, 1.4).unwrap();
//! assert!((f.four_f_lmax_d - 1.069_1).abs() < 5e-5 && (f.p_pstar - 2.138_1).abs() < 5e-5);
//! ```

use super::error::{check_gamma, GasdynError};
use crate::numerics::brent;
use serde::Serialize;

/// Root-finder iterations allowed: about 10 are needed; the limit only catches a broken bracket.
const MAX_ITERATIONS: usize = 200;

/// The Fanno-flow ratios at one Mach number, relative to the sonic state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Fanno {
    /// Mach number M.
    pub mach: f64,
    /// p/p*.
    pub p_pstar: f64,
    /// T/T*.
    pub t_tstar: f64,
    /// ρ/ρ*.
    pub rho_rhostar: f64,
    /// p0/p0*.
    pub p0_p0star: f64,
    /// V/V*.
    pub v_vstar: f64,
    /// 4f L*/D: the friction length to the sonic state, in hydraulic diameters over 4f.
    pub four_f_lmax_d: f64,
}

/// `4f L*/D` at `mach > 0` (see the module doc).
#[inline]
pub fn fanno_four_f_lmax_d(mach: f64, gamma: f64) -> f64 {
    let g = gamma;
    let m2 = mach * mach;
    let two_psi = 2.0 + (g - 1.0) * m2;
    (1.0 - m2) / (g * m2) + (g + 1.0) / (2.0 * g) * ((g + 1.0) * m2 / two_psi).ln()
}

/// The Fanno ratios at `mach > 0` for `gamma > 1`.
pub fn fanno(mach: f64, gamma: f64) -> Result<Fanno, GasdynError> {
    let g = check_gamma(gamma)?;
    if !(mach.is_finite() && mach > 0.0) {
        return Err(GasdynError::OutOfRange {
            what: "mach (must be positive)",
            value: mach,
        });
    }
    let two_psi = 2.0 + (g - 1.0) * mach * mach;
    let t_tstar = (g + 1.0) / two_psi;
    Ok(Fanno {
        mach,
        p_pstar: t_tstar.sqrt() / mach,
        t_tstar,
        rho_rhostar: 1.0 / (mach * t_tstar.sqrt()),
        p0_p0star: (1.0 / t_tstar).powf((g + 1.0) / (2.0 * (g - 1.0))) / mach,
        v_vstar: mach * t_tstar.sqrt(),
        four_f_lmax_d: fanno_four_f_lmax_d(mach, g),
    })
}

/// The supremum of 4fL*/D on the supersonic branch (M → ∞).
#[inline]
pub fn fanno_supersonic_limit(gamma: f64) -> f64 {
    (gamma + 1.0) / (2.0 * gamma) * ((gamma + 1.0) / (gamma - 1.0)).ln() - 1.0 / gamma
}

/// The Mach number of the friction length `four_f_lmax_d ≥ 0`, on the subsonic or the
/// supersonic branch.
///
/// ```
/// let m = arcc::gasdynamics::fanno::mach_from_fanno_length(1.069_1, 1.4, false).unwrap();
/// assert!((m - 0.5).abs() < 1e-4);
/// ```
pub fn mach_from_fanno_length(
    four_f_lmax_d: f64,
    gamma: f64,
    supersonic: bool,
) -> Result<f64, GasdynError> {
    let g = check_gamma(gamma)?;
    let x = four_f_lmax_d;
    let limit = if supersonic {
        fanno_supersonic_limit(g)
    } else {
        f64::INFINITY
    };
    if !(x.is_finite() && x >= 0.0 && x < limit) {
        return Err(GasdynError::OutOfRange {
            what: "four_f_lmax_d (must be in [0, limit of the branch))",
            value: x,
        });
    }
    if x == 0.0 {
        return Ok(1.0);
    }
    let f = |m: f64| fanno_four_f_lmax_d(m, g) - x;
    let (lo, hi) = if supersonic {
        let mut hi = 2.0;
        while f(hi) < 0.0 {
            if hi > 1e150 {
                return Err(GasdynError::OutOfRange {
                    what: "four_f_lmax_d (too close to the supersonic limit)",
                    value: x,
                });
            }
            hi *= 2.0;
        }
        (1.0, hi)
    } else {
        // 4fL*/D ≈ 1/(γM²) as M → 0: halve until past x.
        let mut lo = 0.5;
        while f(lo) < 0.0 {
            lo *= 0.5;
        }
        (lo, 1.0)
    };
    Ok(brent(f, lo, hi, 0.0, MAX_ITERATIONS)?.x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sonic_and_round_trip() {
        let s = fanno(1.0, 1.4).unwrap();
        for r in [s.p_pstar, s.t_tstar, s.rho_rhostar, s.p0_p0star, s.v_vstar] {
            assert!((r - 1.0).abs() < 1e-15);
        }
        assert!(s.four_f_lmax_d.abs() < 1e-15);
        for &(m, sup) in &[(0.05, false), (0.7, false), (1.5, true), (20.0, true)] {
            let back = mach_from_fanno_length(fanno_four_f_lmax_d(m, 1.3), 1.3, sup).unwrap();
            assert!((back / m - 1.0).abs() < 1e-9, "{m} {back}");
        }
        assert!((fanno_supersonic_limit(1.4) - 0.821_5).abs() < 1e-4);
        assert!(mach_from_fanno_length(0.9, 1.4, true).is_err());
    }
}
