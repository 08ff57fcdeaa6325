//! Jet interference: the pressure that the external stream exerts on the nozzle plume's free
//! jet boundary, fed back onto the external nozzle ramp (book §3.8).
//!
//! An under-expanded plume (`p_e/p∞ > 1`) leaves the cowl lip turned outward by the
//! Prandtl–Meyer angle `θ_j = ν(M_j) − ν(M_e)`, where `M_j` is the Mach number at which the
//! exhaust (stagnation pressure `p0e = p_e (1 + (γ−1)/2 M_e²)^(γ/(γ−1))`) reaches the ambient
//! pressure. The free stream under the body, already turned by α, is turned further by `θ_j`
//! at the boundary; the increment of its surface pressure coefficient over the unpowered
//! underside is carried into the plume and acts, times the interference factor, on the nozzle
//! ramp: lift, a forward (thrust-like) axial force on the upward-facing ramp, and a moment. An
//! over-expanded plume turns inward and gives the opposite signs. The P–M relation is also used
//! for the inward turn (a weak-shock approximation), the angle is limited smoothly to ±20°
//! (`θ = θ_max tanh(θ_j/θ_max)`), and the effect fades in as `p0e/p∞` rises from 1 to 2 (no
//! plume can leave the nozzle below `p0e/p∞ = 1`).

use crate::gasdynamics::isentropic::{mach_from_p0_p, p0_p};
use crate::gasdynamics::prandtl_meyer_rad;

/// Ratio of specific heats of the hot H2O-rich exhaust (frozen, mean over the expansion).
pub const GAMMA_EXHAUST: f64 = 1.25;
/// The smooth limit of the jet-boundary turning angle (rad), 20°.
pub const JET_ANGLE_MAX_RAD: f64 = 0.349_065_850_398_865_9;

/// The jet boundary's initial turning angle (rad, outward positive) and the fade-in weight
/// (0–1), for nozzle exit pressure ratio `p_e/p∞` and exit Mach `M_e`. No plume (both zero)
/// when the ratio is zero or the exit flow is not supersonic.
pub fn jet_boundary_angle(exit_pressure_ratio: f64, exit_mach: f64) -> (f64, f64) {
    if exit_pressure_ratio <= 0.0 || exit_mach < 1.0 {
        return (0.0, 0.0);
    }
    let g = GAMMA_EXHAUST;
    let p0_ratio = exit_pressure_ratio * p0_p(exit_mach, g);
    let weight = super::smoothstep(p0_ratio - 1.0);
    if weight == 0.0 {
        return (0.0, 0.0);
    }
    // weight > 0 means p0_ratio > 1, inside the inverse's domain.
    let mj = mach_from_p0_p(p0_ratio, g).map_or(1.0, |m| m.max(1.0));
    let theta = prandtl_meyer_rad(mj, g) - prandtl_meyer_rad(exit_mach, g);
    (
        JET_ANGLE_MAX_RAD * (theta / JET_ANGLE_MAX_RAD).tanh(),
        weight,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matched_plume_does_not_turn() {
        let (t, w) = jet_boundary_angle(1.0, 3.0);
        assert!(t.abs() < 1e-12 && w == 1.0);
        let (t_under, _) = jet_boundary_angle(3.0, 3.0);
        let (t_over, _) = jet_boundary_angle(0.5, 3.0);
        assert!(t_under > 0.0 && t_over < 0.0);
        assert_eq!(jet_boundary_angle(0.0, 3.0), (0.0, 0.0));
    }
}
