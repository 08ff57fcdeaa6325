//! Subsonic flow: lifting-surface theory with Prandtl–Glauert compressibility, and the
//! Polhamus leading-edge-suction analogy for the vortex lift of a slender delta.
//!
//! * Lift-curve slope (potential, "Kp"): the Helmbold–DATCOM lifting-surface formula
//!   `CLα = 2πA / (2 + sqrt(4 + A²β²(1 + tan²Λ½/β²)))` (USAF DATCOM §4.1.3.2; Prandtl–Glauert
//!   enters through `β = sqrt(1 − M²)`). For a delta `tan Λ½ = 2/A`.
//! * Vortex lift: Polhamus, NASA TN D-3767 (1966): the potential leading-edge suction is rotated
//!   to act normal to the surface, `CN = Kp sinα cosα + Kv sin²α`, with
//!   `Kv = (Kp − Kp² K_i) / cos Λ_LE` and `K_i = 1/(πA)`.

use super::AeroError;
use std::f64::consts::PI;

/// The Prandtl–Glauert factor `1 / sqrt(1 − M²)` for `0 ≤ M < 1`.
///
/// ```
/// let f = arcc::aero::subsonic::prandtl_glauert_factor(0.8).unwrap();
/// assert!((f - 1.0 / 0.6).abs() < 1e-12);
/// ```
pub fn prandtl_glauert_factor(mach: f64) -> Result<f64, AeroError> {
    if !(mach.is_finite() && (0.0..1.0).contains(&mach)) {
        return Err(AeroError::input(
            "mach",
            mach,
            "the Prandtl-Glauert factor needs 0 <= M < 1",
        ));
    }
    Ok(1.0 / (1.0 - mach * mach).sqrt())
}

/// Potential lift-curve slope Kp (per rad) of a delta of aspect ratio `aspect_ratio` at
/// compressibility factor `beta = sqrt(1 − M²)`.
#[inline]
pub fn delta_lift_slope(aspect_ratio: f64, beta: f64) -> f64 {
    let a = aspect_ratio;
    // 4 + A²β² + A² tan²Λ½ with tan Λ½ = 2/A.
    2.0 * PI * a / (2.0 + (8.0 + a * a * beta * beta).sqrt())
}

/// Polhamus vortex-lift factor Kv from the potential slope `kp`.
#[inline]
pub fn polhamus_kv(kp: f64, aspect_ratio: f64, cos_sweep: f64) -> f64 {
    (kp - kp * kp / (PI * aspect_ratio)) / cos_sweep
}

/// Thin-airfoil surface pressure coefficient `2θ/β` of a small deflection `theta_rad` at
/// subsonic Mach (Prandtl–Glauert scaling of the incompressible `2θ`).
#[inline]
pub fn surface_cp(theta_rad: f64, mach: f64) -> f64 {
    2.0 * theta_rad / (1.0 - mach * mach).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_below_jones_and_vortex_lift_dominates() {
        // Jones' slender-wing slope πA/2 bounds the lifting-surface slope from above; for slender
        // deltas (A < 2) Polhamus (TN D-3767, fig. 7) finds Kv above Kp.
        for a in [0.5f64, 1.0, 1.5] {
            let kp = delta_lift_slope(a, 1.0);
            let tan_eps = a / 4.0;
            let cos_l = tan_eps / (1.0 + tan_eps * tan_eps).sqrt();
            let kv = polhamus_kv(kp, a, cos_l);
            assert!(kp < PI * a / 2.0 && kv > kp, "A {a}: kp {kp}, kv {kv}");
        }
    }
}
