//! Kinetic temperature of the upper atmosphere, 86 to 1000 km, in four segments
//! defined by NOAA-S/T 76-1562, Part 1 (isothermal 86-91 km, elliptical 91-110 km, linear
//! 110-120 km, exponential 120-1000 km with T∞ = 1000 K and λ = 0.01875 /km).

use super::constants::R0_M;

/// Base of the isothermal segment (m) and its temperature T7 (K).
pub const Z7_M: f64 = 86_000.0;
/// T7, the kinetic temperature at 86 km (K).
pub const T7_K: f64 = 186.8673;
/// Base of the elliptical segment (m).
pub const Z8_M: f64 = 91_000.0;
/// Base of the linear segment (m), where T9 = 240 K.
pub const Z9_M: f64 = 110_000.0;
/// T9 (K).
pub const T9_K: f64 = 240.0;
/// Gradient of the linear segment L_K,9 (K/m).
pub const LK9_K_M: f64 = 12.0e-3;
/// Base of the exponential segment (m), where T10 = 360 K.
pub const Z10_M: f64 = 120_000.0;
/// T10 (K).
pub const T10_K: f64 = 360.0;
/// Exospheric temperature T∞ (K).
pub const TINF_K: f64 = 1000.0;
/// λ of the exponential segment (1/m): 0.01875 /km.
pub const LAMBDA_PER_M: f64 = 0.01875e-3;
/// The ellipse of 91-110 km: centre temperature Tc (K), A (K) and a (m).
const TC_K: f64 = 263.1905;
const ELLIPSE_A_K: f64 = -76.3232;
const ELLIPSE_SMALL_A_M: f64 = -19_942.9;

/// Kinetic temperature T (K) and its gradient dT/dz (K/m) at geometric altitude z (m),
/// 86 km ≤ z ≤ 1000 km.
#[inline]
pub fn temperature_and_gradient(z_m: f64) -> (f64, f64) {
    if z_m <= Z8_M {
        (T7_K, 0.0)
    } else if z_m <= Z9_M {
        let x = (z_m - Z8_M) / ELLIPSE_SMALL_A_M;
        let root = (1.0 - x * x).sqrt();
        (
            TC_K + ELLIPSE_A_K * root,
            -ELLIPSE_A_K / ELLIPSE_SMALL_A_M * x / root,
        )
    } else if z_m <= Z10_M {
        (T9_K + LK9_K_M * (z_m - Z9_M), LK9_K_M)
    } else {
        let ratio = (R0_M + Z10_M) / (R0_M + z_m);
        let xi_m = (z_m - Z10_M) * ratio;
        let decay = (TINF_K - T10_K) * (-LAMBDA_PER_M * xi_m).exp();
        (TINF_K - decay, LAMBDA_PER_M * ratio * ratio * decay)
    }
}
