//! Hypersonic flow: the exact shock-expansion pressure on the vehicle's panels, the
//! tangent-wedge method in hypersonic-similarity form (kept for the jet interference at any
//! supersonic Mach), and the Newtonian stagnation pressure.
//!
//! * Panels ([`panel_cp`]): the exact weak oblique shock for compression and the exact
//!   Prandtl–Meyer expansion ([`crate::gasdynamics::surface_pressure`]). Beyond detachment
//!   (θ > θ_max) the shock stands off and the panel's pressure rises toward the stagnation
//!   value; there a bridge linear in sin²θ joins the detachment pressure (at β_max) to the
//!   modified-Newtonian `Cp_max` at θ = 90°, continuous with the attached value. (Newtonian
//!   theory's own variable is sin²θ, Anderson §3.2.)
//! * Compression, tangent wedge (Anderson, *Hypersonic and High-Temperature Gas Dynamics*,
//!   2nd ed., eq. 14.11 and §14.4): `Cp = 2θ²[(γ+1)/4 + sqrt(((γ+1)/4)² + 1/K²)]`. Here
//!   `K = βθ` with `β = sqrt(M² − 1)` (Van Dyke's unified supersonic–hypersonic similarity, so
//!   that `Cp → 2θ/β`, Ackeret, as `K → 0`).
//! * Expansion, Prandtl–Meyer in similarity form (Anderson eq. 14.19):
//!   `Cp = (2/(γK²)) θ² [(1 − (γ−1)K/2)^(2γ/(γ−1)) − 1]`, down to the vacuum limit.
//! * Newtonian theory (Anderson §3.2): `Cp = Cp_max sin²θ`, with `Cp_max = 2` (Newton) or the
//!   stagnation value behind a normal shock (modified Newtonian, Lees), here from the Rayleigh
//!   pitot formula ([`crate::gasdynamics::normal_shock::rayleigh_pitot_p02_p1`]). The vehicle
//!   uses it for the blunt nose cap (hemisphere, `CD = Cp_max/2`).

use super::AeroError;
use crate::constants::GAMMA_AIR;
use crate::gasdynamics::normal_shock::rayleigh_pitot_p02_p1;
use crate::gasdynamics::oblique_shock::theta_max;
use crate::gasdynamics::surface_pressure::shock_expansion_cp;

/// Pressure coefficient of a sharp panel that turns a stream of `mach > 1` by `theta_rad`
/// (compression positive): exact shock-expansion theory, and past detachment the bridge to
/// the stagnation pressure (module doc).
pub fn panel_cp(theta_rad: f64, mach: f64) -> f64 {
    let g = GAMMA_AIR;
    if let Some(cp) = shock_expansion_cp(mach, theta_rad, g) {
        return cp;
    }
    let (t_max, b_max) = theta_max(mach, g);
    let mn = mach * b_max.sin();
    let cp_det = 2.0 / (g + 1.0) * 2.0 * (mn * mn - 1.0) / (mach * mach);
    let s2 = |t: f64| t.min(std::f64::consts::FRAC_PI_2).sin().powi(2);
    let w = ((s2(theta_rad) - s2(t_max)) / (1.0 - s2(t_max))).clamp(0.0, 1.0);
    cp_det + w * (stagnation_cp_max(mach) - cp_det)
}

/// Newtonian pressure coefficient `Cp_max sin²θ` of a surface inclined by `theta_rad` to the
/// flow (zero on shadowed surfaces, `θ ≤ 0`).
#[inline]
pub fn newtonian_cp(theta_rad: f64, cp_max: f64) -> f64 {
    if theta_rad <= 0.0 {
        0.0
    } else {
        let s = theta_rad.sin();
        cp_max * s * s
    }
}

/// Lift and drag coefficients `(CL, CD)` of a flat plate at `alpha_rad` by Newtonian theory
/// with stagnation coefficient `cp_max` (2 for Newton's own theory), pressure on the windward
/// face only.
///
/// ```
/// let (cl, cd) = arcc::aero::hypersonic::newtonian_flat_plate(10f64.to_radians(), 2.0).unwrap();
/// assert!((cl - 0.05939).abs() < 1e-5 && (cd - 0.01047).abs() < 1e-5);
/// ```
pub fn newtonian_flat_plate(alpha_rad: f64, cp_max: f64) -> Result<(f64, f64), AeroError> {
    if !(alpha_rad.is_finite() && alpha_rad.abs() <= std::f64::consts::FRAC_PI_2) {
        return Err(AeroError::input(
            "alpha_rad",
            alpha_rad,
            "must be finite and within ±π/2",
        ));
    }
    if !(cp_max.is_finite() && cp_max > 0.0) {
        return Err(AeroError::input(
            "cp_max",
            cp_max,
            "must be finite and positive",
        ));
    }
    let cn = newtonian_cp(alpha_rad.abs(), cp_max) * alpha_rad.signum();
    Ok((cn * alpha_rad.cos(), cn * alpha_rad.sin()))
}

/// Stagnation pressure coefficient behind a normal shock, `(p02/p1 − 1)/(γM²/2)`, by the
/// Rayleigh pitot formula, for `mach ≥ 1` (the modified-Newtonian `Cp_max`; 1.839 as M → ∞).
#[inline]
pub fn stagnation_cp_max(mach: f64) -> f64 {
    let m2 = mach * mach;
    let g = GAMMA_AIR;
    (rayleigh_pitot_p02_p1(mach, g) - 1.0) / (0.5 * g * m2)
}

/// Surface pressure coefficient of a surface that turns the flow by `theta_rad` (compression
/// positive) at `beta = sqrt(M² − 1) > 0`: tangent wedge for compression, similarity
/// Prandtl–Meyer for expansion. Continuous with slope `2/β` through `θ = 0`.
#[inline]
pub fn tangent_wedge_cp(theta_rad: f64, beta: f64) -> f64 {
    const C: f64 = (GAMMA_AIR + 1.0) / 4.0;
    if theta_rad >= 0.0 {
        // 2θ²[C + sqrt(C² + 1/(βθ)²)], written without the 1/θ singularity.
        let t = theta_rad;
        2.0 * t * (C * t + (C * C * t * t + 1.0 / (beta * beta)).sqrt())
    } else {
        let k = -theta_rad * beta;
        let base = (1.0 - 0.5 * (GAMMA_AIR - 1.0) * k).max(0.0);
        // 2γ/(γ−1) = 7 for γ = 1.4.
        (2.0 / (GAMMA_AIR * beta * beta)) * (base.powi(7) - 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cp_max_limits() {
        // Anderson, Hypersonic, §3.3: Cp_max → 1.839 for γ = 1.4 as M → ∞; at M = 1 the pitot
        // pressure is the isentropic stagnation value, p0/p = 1.8929.
        assert!((stagnation_cp_max(1e4) - 1.839).abs() < 1e-3);
        assert!((stagnation_cp_max(1.0) - (1.892_929 - 1.0) / 0.7).abs() < 1e-5);
    }

    #[test]
    fn small_deflection_is_ackeret() {
        let beta = 3.0;
        let t = 1e-6;
        assert!((tangent_wedge_cp(t, beta) / (2.0 * t / beta) - 1.0).abs() < 1e-5);
        assert!((tangent_wedge_cp(-t, beta) / (-2.0 * t / beta) - 1.0).abs() < 1e-5);
    }

    #[test]
    fn panel_is_continuous_through_detachment() {
        // Just below and above θ_max the attached and bridged pressures meet: 1e-4 of Cp,
        // the weak branch's vertical tangent there (Cp moves by about sqrt(Δθ)).
        for &m in &[4.0, 8.0, 20.0] {
            let (t, _) = theta_max(m, GAMMA_AIR);
            let lo = panel_cp(t * (1.0 - 1e-9), m);
            let hi = panel_cp(t * (1.0 + 1e-9), m);
            assert!((hi / lo - 1.0).abs() < 1e-4, "M {m}: {lo} {hi}");
            assert!(panel_cp(std::f64::consts::FRAC_PI_2, m) == stagnation_cp_max(m));
        }
    }

    #[test]
    fn strong_shock_limit() {
        // K → ∞: Cp → (γ+1)θ² (Anderson eq. 14.12).
        let t = 0.2;
        assert!((tangent_wedge_cp(t, 1e6) / (2.4 * t * t) - 1.0).abs() < 1e-6);
    }
}
