//! The pitch attitude controller: a PID on the pitch error that asks for an angular
//! acceleration, turned into a moment by the assumed inertia and shared between the elevon
//! (while the dynamic pressure gives it authority) and reaction control (above the air).
//!
//! Law (rate feedback on the measurement, so a step in the command gives no derivative kick):
//!
//! θ̈_cmd = ωₙ² (e + kᵢ ∫e dt) − 2 ζ ωₙ θ̇,   e = θ_cmd − θ,   M = I θ̈_cmd
//!
//! written as a rate loop, θ̈_cmd = 2ζωₙ (θ̇_d − θ̇) + ωₙ² kᵢ ∫e with θ̇_d = ωₙ e / (2ζ), and
//! the desired rate limited to the braking curve √(a_avail |e|) of half the available angular
//! acceleration a_avail (elevon and reaction control at their limits), so that large steps
//! with saturated actuators stop without overshoot (the phase-plane idea of time-optimal
//! attitude control, Wie, *Space Vehicle Dynamics and Control*, §7.3). For small errors the
//! law is the linear PID above.
//!
//! A second-order loop with natural frequency ωₙ and damping ζ (Franklin, Powell &
//! Emami-Naeini, *Feedback Control of Dynamic Systems*, §3.3: 5 % settling time ≈ 3 / (ζ ωₙ)
//! for ζ < 1, longer here by the hold of one macro step). Anti-windup: the integral is
//! clamped to `max_integral_rad_s2` and frozen while the moment saturates in the direction of
//! the error, while the rate is limited, and outside a 1° error zone (conditional
//! integration, Åström & Hägglund, *Advanced PID Control*, §3.5).
//!
//! Blend: the elevon share w rises smoothly from 0 at `blend_low_dynamic_pressure_pa` to 1 at
//! `blend_high_dynamic_pressure_pa`; reaction control supplies what the elevon does not, up to
//! `max_control_moment_nm`, and is off when w = 1.

use super::params::GuidanceParams;
use serde::{Deserialize, Serialize};

/// The controller's memory.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PitchController {
    /// The integral term, as an angular acceleration (rad/s²).
    pub integral_rad_s2: f64,
}

/// The actuator commands of one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeCommand {
    /// Elevon deflection (rad).
    pub elevon_rad: f64,
    /// Reaction-control moment (N·m).
    pub control_moment_nm: f64,
    /// The moment asked for by the PID (N·m), before saturation.
    pub demanded_moment_nm: f64,
}

/// The integral acts only within this pitch error (rad), 1°: large steps are the proportional
/// and rate terms' work, and integrating them would only wind the integrator up.
pub const INTEGRATION_ZONE_RAD: f64 = std::f64::consts::PI / 180.0;

/// Share of the moment given to the elevon at dynamic pressure `q_pa` (smoothstep, 0..1).
pub fn elevon_share(p: &GuidanceParams, q_pa: f64) -> f64 {
    let x = ((q_pa - p.blend_low_dynamic_pressure_pa)
        / (p.blend_high_dynamic_pressure_pa - p.blend_low_dynamic_pressure_pa))
        .clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

impl PitchController {
    /// One control update: pitch command and measurement (rad), the pitch rate relative to
    /// the local horizontal (rad/s), the dynamic pressure (Pa) and the step (s).
    pub fn update(
        &mut self,
        p: &GuidanceParams,
        pitch_command_rad: f64,
        pitch_rad: f64,
        pitch_dot_rad_s: f64,
        q_pa: f64,
        step_s: f64,
    ) -> AttitudeCommand {
        let w_n = p.pitch_natural_frequency_rad_s;
        let e = wrap_pi(pitch_command_rad - pitch_rad);
        let w = elevon_share(p, q_pa);
        let per_rad = q_pa * p.elevon_moment_m3_rad;
        let zeta = p.pitch_damping_ratio;
        let avail_nm = w * per_rad.abs() * p.max_elevon_rad
            + if w < 1.0 {
                p.max_control_moment_nm
            } else {
                0.0
            };
        let a_avail = avail_nm / p.pitch_inertia_kg_m2;
        let rate_limit = (a_avail * e.abs()).sqrt();
        let rate_d = (w_n * e / (2.0 * zeta)).clamp(-rate_limit, rate_limit);
        let accel = 2.0 * zeta * w_n * (rate_d - pitch_dot_rad_s) + self.integral_rad_s2;
        let demanded = p.pitch_inertia_kg_m2 * accel;
        let elevon = if w > 0.0 && per_rad.abs() > 1e-9 {
            (w * demanded / per_rad).clamp(-p.max_elevon_rad, p.max_elevon_rad)
        } else {
            0.0
        };
        let from_elevon = elevon * per_rad;
        let rcs = if w < 1.0 {
            (demanded - from_elevon).clamp(-p.max_control_moment_nm, p.max_control_moment_nm)
        } else {
            0.0
        };
        let achieved = from_elevon + rcs;
        let saturated = (achieved - demanded).abs() > 1e-6 * demanded.abs().max(1.0);
        let rate_limited = rate_d.abs() < (w_n * e / (2.0 * zeta)).abs();
        let pushing_limit = saturated && e * demanded > 0.0;
        if !pushing_limit && !rate_limited && e.abs() < INTEGRATION_ZONE_RAD {
            let limit = p.max_integral_rad_s2;
            self.integral_rad_s2 = (self.integral_rad_s2
                + w_n * w_n * p.pitch_integral_rate_1_s * e * step_s)
                .clamp(-limit, limit);
        }
        AttitudeCommand {
            elevon_rad: elevon,
            control_moment_nm: rcs,
            demanded_moment_nm: demanded,
        }
    }
}

/// An angle wrapped into (−π, π].
pub fn wrap_pi(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w <= -PI {
        w + TAU
    } else {
        w
    }
}
