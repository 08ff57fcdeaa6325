//! The steering laws of the atmospheric phases: flight-path control by angle of attack
//! (dynamic inversion of the normal force balance), the constant-dynamic-pressure climb, and
//! the throttle limits.

use super::params::GuidanceParams;
use crate::constants::G0_M_S2;
use crate::dynamics::earth::{EQUATORIAL_RADIUS_M, GM_M3_S2};

/// Gas constant of dry air (J/(kg·K)), USSA 1976.
const R_AIR_J_KG_K: f64 = 287.053;

/// The flight state the atmospheric laws use.
#[derive(Clone, Copy, Debug)]
pub struct AirState {
    /// Earth-relative speed (m/s).
    pub speed_m_s: f64,
    /// Flight-path angle (rad).
    pub gamma_rad: f64,
    /// Dynamic pressure (Pa).
    pub q_pa: f64,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Thrust now (N).
    pub thrust_n: f64,
    /// Engine force along body z, upward (N).
    pub thrust_normal_n: f64,
    /// Altitude (m).
    pub altitude_m: f64,
}

/// The range of angle of attack allowed at this state, (lowest, highest) (rad): within
/// ±`max_alpha_rad`, and where the whole normal force, the lift q (S CLα) α plus the engine's
/// own normal force F_n (an ARCC's nozzle ramp), stays within ±`max_normal_load_factor` m g₀.
/// The structure carries the sum: with the ramp pushing up, a nose-down α that cancels it
/// loads the airframe less, not more.
pub fn alpha_range_rad(p: &GuidanceParams, s: &AirState) -> (f64, f64) {
    let lift_per_rad = (s.q_pa * p.lift_slope_area_m2_rad).max(1e-9);
    let n_max_n = p.max_normal_load_factor * s.mass_kg * G0_M_S2;
    let lo = ((-n_max_n - s.thrust_normal_n) / lift_per_rad).max(-p.max_alpha_rad);
    let hi = ((n_max_n - s.thrust_normal_n) / lift_per_rad).min(p.max_alpha_rad);
    if lo <= hi {
        (lo, hi)
    } else {
        // The engine's normal force alone exceeds the limit: the α that comes closest.
        let a = if s.thrust_normal_n > 0.0 { lo } else { hi };
        (a, a)
    }
}

/// Flight-path control: the pitch that turns the flight path toward `gamma_cmd_rad` at the
/// rate k_γ (γ_cmd − γ), from the normal force balance
/// m V γ̇ = (q S CLα + T) α + F_n − m (g − V²/r) cos γ solved for α, then limited, where F_n
/// is the engine's own normal force (an ARCC's nozzle ramp).
/// Returns (pitch command, angle of attack command).
pub fn flight_path_pitch(p: &GuidanceParams, s: &AirState, gamma_cmd_rad: f64) -> (f64, f64) {
    let v = s.speed_m_s.max(30.0);
    let r = EQUATORIAL_RADIUS_M + s.altitude_m;
    let g_eff = GM_M3_S2 / (r * r) - v * v / r;
    let gamma_dot = p.flight_path_gain_1_s * (gamma_cmd_rad - s.gamma_rad);
    let normal_n = s.mass_kg * (v * gamma_dot + g_eff * s.gamma_rad.cos()) - s.thrust_normal_n;
    let per_rad = s.q_pa * p.lift_slope_area_m2_rad + s.thrust_n.max(0.0);
    let (lo, hi) = alpha_range_rad(p, s);
    let alpha = if per_rad > 1.0 {
        (normal_n / per_rad).clamp(lo, hi)
    } else {
        0.0
    };
    (s.gamma_rad + alpha, alpha)
}

/// Density scale height of an isothermal layer R T / g₀ (m); the q loop's feedback absorbs
/// the lapse-rate correction.
pub fn scale_height_m(temperature_k: f64) -> f64 {
    R_AIR_J_KG_K * temperature_k.max(150.0) / G0_M_S2
}

/// The dynamic pressure the constant-q law holds at this Mach number (Pa), and its slope
/// d q_T/dM (Pa): `transonic_dynamic_pressure_pa` up to `transonic_end_mach`, then linear in
/// Mach to `climb_dynamic_pressure_pa` at `climb_q_mach`, held above.
pub fn q_target_pa(p: &GuidanceParams, mach: f64) -> (f64, f64) {
    let (q0, q1) = (p.transonic_dynamic_pressure_pa, p.climb_dynamic_pressure_pa);
    let (m0, m1) = (p.transonic_end_mach, p.climb_q_mach);
    if mach <= m0 {
        (q0, 0.0)
    } else if mach >= m1 {
        (q1, 0.0)
    } else {
        let slope = (q1 - q0) / (m1 - m0);
        (q0 + slope * (mach - m0), slope)
    }
}

/// The flight-path angle that holds the dynamic pressure on its target q_T: with q = ½ρV²
/// and ρ ∝ e^(−h/H), q̇/q = 2V̇/V − V sin γ / H, so asking q̇/q = q̇_T/q_T − e/τ_q − kᵢ∫e
/// (e = q/q_T − 1) gives sin γ = (H/V) (2V̇/V − q̇_T/q_T + e/τ_q + kᵢ∫e), where
/// `q_target_rate_1_s` is q̇_T/q_T. Clamped to [−5°, `max_q_flight_path_angle_rad`].
pub fn constant_q_gamma(
    p: &GuidanceParams,
    s: &AirState,
    q_target_pa: f64,
    q_target_rate_1_s: f64,
    accel_m_s2: f64,
    temperature_k: f64,
    q_error_integral_s: f64,
) -> f64 {
    let v = s.speed_m_s.max(30.0);
    let h = scale_height_m(temperature_k);
    let e = s.q_pa / q_target_pa - 1.0;
    let sin_g = h / v
        * (2.0 * accel_m_s2 / v - q_target_rate_1_s
            + e / p.q_time_constant_s
            + p.q_integral_gain_1_s2 * q_error_integral_s);
    sin_g
        .clamp(
            (-5.0_f64).to_radians().sin(),
            p.max_q_flight_path_angle_rad.sin(),
        )
        .asin()
}

/// Throttle that keeps the axial acceleration under `max_axial_load_factor`, from the full
/// thrust estimate (1 when it is unknown).
pub fn load_limited_throttle(p: &GuidanceParams, full_thrust_n: f64, mass_kg: f64) -> f64 {
    if full_thrust_n <= 0.0 {
        return 1.0;
    }
    (p.max_axial_load_factor * G0_M_S2 * mass_kg / full_thrust_n).clamp(0.0, 1.0)
}

/// Throttle factor that bleeds thrust when the dynamic pressure exceeds `q_hold_pa`
/// (proportional, gain `q_throttle_gain` per unit of relative excess, floor 0.2).
pub fn q_limited_factor(p: &GuidanceParams, q_pa: f64, q_hold_pa: f64) -> f64 {
    let excess = q_pa / q_hold_pa - 1.0;
    (1.0 - p.q_throttle_gain * excess.max(0.0)).clamp(0.2, 1.0)
}
