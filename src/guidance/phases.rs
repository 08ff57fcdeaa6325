//! The flight phases: the entry condition of each (in [`next_phase`]) and the law each flies
//! (in [`law`]). Phases only move forward, so each is entered at most once.
//!
//! | phase | entered when | law |
//! |---|---|---|
//! | 0 takeoff roll | start on the ground | full throttle, pitch 0 |
//! | 1 rotation | speed ≥ `rotation_speed_m_s` | pitch ramps at 3°/s to `rotation_pitch_rad` |
//! | 2 climb | wheels off the runway | flight path to `climb_flight_path_angle_rad` |
//! | 3 constant-q | q ≥ 97 % of the q target ([`laws::q_target_pa`]: `transonic_dynamic_pressure_pa`, then `climb_dynamic_pressure_pa`), off the ground | flight path from the q law, thrust bled above the target |
//! | 4 transition | Mach ≥ `transition_mach`, altitude ≥ `transition_altitude_m`, or the air flow falls below `transition_air_flow_kg_s` | pull-up to `pullup_flight_path_angle_rad` |
//! | 5 rocket ascent | γ ≥ 95 % of the pull-up angle, or q < `blend_low_dynamic_pressure_pa` | PEG linear-tangent steering to the transfer orbit |
//! | 6 coast | apoapsis reaches the target (fractional last step) | engine off, pitch 0 |
//! | 7 insertion | time to apoapsis ≤ half the insertion burn | thrust along the velocity to go to the target conic |
//! | 8 done | velocity to go used up | engine off, `mission_complete` |

use super::conic::{self, PlanarState};
use super::floor;
use super::laws::{self, AirState};
use super::steering::{self, BurnoutTarget, ThrustProfile};
use super::{Guidance, GuidanceInputs, GuidanceParams, Phase};
use crate::constants::G0_M_S2;
use crate::dynamics::earth::{EQUATORIAL_RADIUS_M, GM_M3_S2};
use nalgebra::Vector3;

/// Rate of the pitch ramp in the rotation (rad/s): 3°/s.
const ROTATION_RATE_RAD_S: f64 = 3.0 * std::f64::consts::PI / 180.0;
/// Time to go below which the ascent steering holds its last pitch (s).
const TERMINAL_TIME_S: f64 = 8.0;
/// Speed still to gain below which a burn is cut off (m/s): 1 cm/s moves an apsis of a low
/// orbit by about 35 m.
const CUTOFF_DV_M_S: f64 = 0.01;
/// How long before the insertion burn the vehicle turns to its attitude (s).
const ALIGN_LEAD_S: f64 = 60.0;
/// Pitch error above which the insertion burn waits for the attitude (rad): 5°.
const ALIGN_TOLERANCE_RAD: f64 = 5.0 * std::f64::consts::PI / 180.0;
/// Newton iterations per step of the steering solution.
const STEERING_ITERATIONS: u32 = 6;

/// Quantities derived once per step from the inputs.
#[derive(Clone, Copy, Debug)]
pub struct Context {
    /// The in-plane inertial state.
    pub planar: PlanarState,
    /// The air-data state.
    pub air: AirState,
    /// Target periapsis radius of the osculating conic (m): the target periapsis altitude,
    /// raised by the osculating periapsis minus the J2 lowest altitude of the current orbit.
    pub r_p_m: f64,
    /// Target apoapsis radius (m).
    pub r_a_m: f64,
    /// Speed increment the current step applies with the thrust now acting (m/s).
    pub dv_this_step_m_s: f64,
    /// Full-throttle acceleration estimate (m/s²).
    pub full_accel_m_s2: f64,
    /// The macro step (s).
    pub step_s: f64,
}

impl Context {
    /// Derives the context.
    pub fn new(g: &Guidance, inp: &GuidanceInputs, step_s: f64) -> Self {
        let r = Vector3::new(
            inp.position_eci_x_m,
            inp.position_eci_y_m,
            inp.position_eci_z_m,
        );
        let v = Vector3::new(
            inp.velocity_eci_x_m_s,
            inp.velocity_eci_y_m_s,
            inp.velocity_eci_z_m_s,
        );
        let mut planar = PlanarState::from_eci(&r, &v);
        if planar.r_m.is_nan() || planar.r_m <= 1e6 {
            // No usable ECI state (for example all zeros): fall back on the altitude.
            planar = PlanarState {
                r_m: EQUATORIAL_RADIUS_M + inp.altitude_m,
                v_r_m_s: 0.0,
                v_t_m_s: 0.0,
            };
        }
        let mass = inp.mass_kg.max(1.0);
        let p = &g.params;
        Self {
            planar,
            air: AirState {
                speed_m_s: inp.speed_m_s,
                gamma_rad: inp.flight_path_angle_rad,
                q_pa: inp.dynamic_pressure_pa,
                mass_kg: mass,
                thrust_n: inp.thrust_axial_n,
                thrust_normal_n: inp.thrust_normal_n,
                altitude_m: inp.altitude_m,
            },
            // The target periapsis is the lowest altitude under J2: aim the osculating conic
            // higher by what J2 takes off the current orbit's osculating periapsis (0 when
            // vehicle_dynamics does not publish it, or far from orbit).
            r_p_m: EQUATORIAL_RADIUS_M
                + p.target_periapsis_altitude_m
                + (inp.periapsis_altitude_m - inp.j2_periapsis_altitude_m),
            r_a_m: EQUATORIAL_RADIUS_M + p.target_apoapsis_altitude_m,
            dv_this_step_m_s: inp.thrust_axial_n.max(0.0) / mass * step_s,
            full_accel_m_s2: if g.full_thrust_n > 0.0 {
                g.full_thrust_n / mass
            } else {
                inp.thrust_axial_n.max(0.0) / mass
            },
            step_s,
        }
    }
}

/// The phase to start in: the runway roll on the ground; in flight (a mid-ascent start) the
/// phase whose entry condition the state already meets.
pub fn initial_phase(p: &GuidanceParams, inp: &GuidanceInputs) -> Phase {
    if inp.on_ground {
        return Phase::TakeoffRoll;
    }
    let past_transition =
        inp.mach >= p.transition_mach || inp.altitude_m >= p.transition_altitude_m;
    if past_transition {
        if inp.flight_path_angle_rad >= 0.95 * p.pullup_flight_path_angle_rad
            || inp.dynamic_pressure_pa < p.blend_low_dynamic_pressure_pa
        {
            Phase::RocketAscent
        } else {
            Phase::Transition
        }
    } else if inp.dynamic_pressure_pa >= 0.97 * laws::q_target_pa(p, inp.mach).0 {
        Phase::ConstantQ
    } else {
        Phase::Climb
    }
}

/// Horizontal speed still to gain for the target apoapsis after the current step (m/s).
fn ascent_dv_next(g: &Guidance, c: &Context, inp: &GuidanceInputs) -> f64 {
    let r_transfer = c.r_a_m + g.params.transfer_apoapsis_bias_m;
    let needed = conic::horizontal_speed_for_apoapsis(&c.planar, r_transfer).unwrap_or(0.0);
    (needed - c.planar.v_t_m_s) - c.dv_this_step_m_s * inp.pitch_rad.cos().max(0.0)
}

/// The velocity to go to the target conic at the current radius, (radial, horizontal) (m/s).
///
/// The branch of the conic (ascending or descending) is chosen when the coast ends and then
/// kept, so the direction never flips across the apsis: ascending while the vehicle is still
/// below the target apoapsis (the burn then also lifts the apoapsis back to the target).
fn velocity_to_go(g: &Guidance, c: &Context) -> (f64, f64) {
    let ascending = g
        .insertion_ascending
        .unwrap_or(c.planar.r_m < c.r_a_m || c.planar.v_r_m_s >= 0.0);
    let (vr, vt) = conic::required_velocity(c.planar.r_m, c.r_p_m, c.r_a_m, ascending);
    (vr - c.planar.v_r_m_s, vt - c.planar.v_t_m_s)
}

/// The velocity to go along the thrust direction after the current step (m/s).
fn insertion_dv_next(g: &Guidance, c: &Context) -> f64 {
    let (gr, gt) = velocity_to_go(g, c);
    let (s, co) = g.outputs.pitch_command_rad.sin_cos();
    gr * s + gt * co - c.dv_this_step_m_s
}

/// Time until the insertion burn should start (s): half its duration before the vehicle
/// climbs through the target apoapsis radius, or before the apoapsis of the coast arc,
/// whichever comes first (the radius crossing is extrapolated with the radial speed).
fn insertion_lead_s(g: &Guidance, c: &Context) -> f64 {
    if c.planar.v_r_m_s <= 0.0 {
        return 0.0;
    }
    let (gr, gt) = velocity_to_go(g, c);
    let a_ins = (g.params.insertion_throttle * c.full_accel_m_s2).max(1e-3);
    let half_burn_s = 0.5 * gr.hypot(gt) / a_ins;
    let to_radius_s = ((c.r_a_m - c.planar.r_m) / c.planar.v_r_m_s).max(0.0);
    c.planar.time_to_apoapsis_s().min(to_radius_s) - half_burn_s
}

/// Speed still to gain below which a burn ends (m/s): [`CUTOFF_DV_M_S`], or half a step at
/// the engine's throttle floor if that is more (the engine cannot give less than a floor step,
/// [`floor::floor_cutoff_dv_m_s`], at the full step gain: the larger of the burns' gains).
fn cutoff_dv(c: &Context, inp: &GuidanceInputs) -> f64 {
    let per_unit = c.full_accel_m_s2 * c.step_s;
    CUTOFF_DV_M_S.max(floor::floor_cutoff_dv_m_s(per_unit, inp.min_throttle))
}

fn transition_due(g: &Guidance, inp: &GuidanceInputs) -> bool {
    let p = &g.params;
    let air_gone = p.transition_air_flow_kg_s > 0.0
        && g.air_flow_seen
        && inp.air_flow_kg_s < p.transition_air_flow_kg_s;
    inp.mach >= p.transition_mach || inp.altitude_m >= p.transition_altitude_m || air_gone
}

/// The next phase when the current phase's exit condition holds.
pub fn next_phase(g: &Guidance, c: &Context, inp: &GuidanceInputs) -> Option<Phase> {
    let p = &g.params;
    // The one step back: a touchdown while holding q returns to the climb law, which flies
    // off the runway again (holding q on the wheels would command a nose-down flight path).
    if g.phase == Phase::ConstantQ && inp.on_ground {
        return Some(Phase::Climb);
    }
    let next = match g.phase {
        Phase::TakeoffRoll => inp.speed_m_s >= p.rotation_speed_m_s,
        Phase::Rotation => !inp.on_ground,
        // Airborne only: a vehicle that settles back on the runway keeps the climb law (which
        // pitches up to lift off again) instead of holding q on its wheels.
        Phase::Climb => {
            !inp.on_ground
                && (inp.dynamic_pressure_pa >= 0.97 * laws::q_target_pa(p, inp.mach).0
                    || transition_due(g, inp))
        }
        Phase::ConstantQ => transition_due(g, inp),
        Phase::Transition => {
            inp.flight_path_angle_rad >= 0.95 * p.pullup_flight_path_angle_rad
                || inp.dynamic_pressure_pa < p.blend_low_dynamic_pressure_pa
        }
        Phase::RocketAscent => ascent_dv_next(g, c, inp) <= cutoff_dv(c, inp),
        Phase::Coast => insertion_lead_s(g, c) <= c.step_s,
        Phase::Insertion => insertion_dv_next(g, c) <= cutoff_dv(c, inp),
        Phase::Done => false,
    };
    let order = [
        Phase::TakeoffRoll,
        Phase::Rotation,
        Phase::Climb,
        Phase::ConstantQ,
        Phase::Transition,
        Phase::RocketAscent,
        Phase::Coast,
        Phase::Insertion,
        Phase::Done,
    ];
    next.then(|| order[(g.phase.number() as usize + 1).min(8)])
}

/// The pitch command (rad) and throttle of the current phase.
pub fn law(g: &mut Guidance, c: &Context, inp: &GuidanceInputs, step_s: f64) -> (f64, f64) {
    let p = g.params;
    let base = laws::load_limited_throttle(&p, g.full_thrust_n, c.air.mass_kg);
    let q_max = laws::q_limited_factor(&p, c.air.q_pa, p.max_dynamic_pressure_pa);
    match g.phase {
        Phase::TakeoffRoll => (0.0, base),
        Phase::Rotation => {
            let from = g
                .outputs
                .pitch_command_rad
                .max(inp.pitch_rad.min(p.rotation_pitch_rad));
            (
                (from + ROTATION_RATE_RAD_S * step_s).min(p.rotation_pitch_rad),
                base,
            )
        }
        Phase::Climb => (
            laws::flight_path_pitch(&p, &c.air, p.climb_flight_path_angle_rad).0,
            base * q_max,
        ),
        Phase::ConstantQ => {
            let (q_target, dq_dmach) = laws::q_target_pa(&p, inp.mach);
            let e = c.air.q_pa / q_target - 1.0;
            // q̇_T/q_T = (dq_T/dM) (V̇/a) / q_T, with a = V/M.
            let mach_rate_1_s = g.speed_rate_m_s2 * inp.mach / c.air.speed_m_s.max(30.0);
            let gamma = laws::constant_q_gamma(
                &p,
                &c.air,
                q_target,
                dq_dmach * mach_rate_1_s / q_target,
                g.speed_rate_m_s2,
                inp.ambient_temperature_k,
                g.q_error_integral_s,
            );
            let bleed = laws::q_limited_factor(&p, c.air.q_pa, q_target);
            // Anti-windup: integrate only while neither the flight-path clamp nor the thrust
            // bleed is acting.
            let clamped = gamma >= p.max_q_flight_path_angle_rad - 1e-9
                || gamma <= (-5.0_f64).to_radians() + 1e-9;
            if !clamped && bleed >= 1.0 {
                g.q_error_integral_s = (g.q_error_integral_s + e * step_s).clamp(-20.0, 20.0);
            }
            let pitch = laws::flight_path_pitch(&p, &c.air, gamma).0;
            (pitch, base * bleed.min(q_max))
        }
        Phase::Transition => (
            laws::flight_path_pitch(&p, &c.air, p.pullup_flight_path_angle_rad).0,
            base * q_max,
        ),
        Phase::RocketAscent => ascent(g, c, inp, base, step_s),
        Phase::Coast => {
            // Turn to the insertion attitude during the last minute of the coast.
            let (gr, gt) = velocity_to_go(g, c);
            let lead_s = insertion_lead_s(g, c);
            (
                if lead_s < ALIGN_LEAD_S && gr.hypot(gt) > 1.0 {
                    gr.atan2(gt)
                } else {
                    0.0
                },
                0.0,
            )
        }
        Phase::Done => (0.0, 0.0),
        Phase::Insertion => {
            if g.insertion_ascending.is_none() {
                g.insertion_ascending = Some(c.planar.r_m < c.r_a_m || c.planar.v_r_m_s >= 0.0);
            }
            let (gr, gt) = velocity_to_go(g, c);
            let pitch = if gr.hypot(gt) > 1.0 {
                gr.atan2(gt)
            } else {
                g.outputs.pitch_command_rad
            };
            let left = insertion_dv_next(g, c);
            let aligned = (pitch - inp.pitch_rad).abs() < ALIGN_TOLERANCE_RAD;
            let throttle = if !aligned {
                0.0
            } else {
                floor::burn_end_throttle(
                    p.insertion_throttle,
                    left,
                    c.full_accel_m_s2 * step_s,
                    inp.min_throttle,
                )
            };
            (pitch, throttle)
        }
    }
}

/// The transfer orbit's periapsis state at the burnout altitude: v_r = 0 and the speed that
/// puts the apoapsis at the target.
pub fn burnout_target(p: &GuidanceParams) -> BurnoutTarget {
    let r_bo = EQUATORIAL_RADIUS_M + p.burnout_altitude_m;
    let r_a = EQUATORIAL_RADIUS_M + p.target_apoapsis_altitude_m + p.transfer_apoapsis_bias_m;
    let v_t = (2.0 * GM_M3_S2 * r_a / (r_bo * (r_bo + r_a))).sqrt();
    BurnoutTarget {
        r_m: r_bo,
        v_r_m_s: 0.0,
        v_t_m_s: v_t,
    }
}

fn ascent(
    g: &mut Guidance,
    c: &Context,
    inp: &GuidanceInputs,
    base: f64,
    step_s: f64,
) -> (f64, f64) {
    let p = g.params;
    let pitch = match g.frozen_pitch_rad {
        Some(x) => x,
        None => {
            let thrust = ThrustProfile {
                a0_m_s2: c.full_accel_m_s2.max(0.1),
                exhaust_speed_m_s: if g.exhaust_speed_m_s > 0.0 {
                    g.exhaust_speed_m_s
                } else {
                    4300.0
                },
                a_max_m_s2: p.max_axial_load_factor * G0_M_S2,
            };
            let target = burnout_target(&p);
            let guess = match g.steering {
                Some(s) => s.t_go_s - step_s,
                None => {
                    (target.v_t_m_s - c.planar.v_t_m_s).max(100.0)
                        / thrust.a0_m_s2.min(thrust.a_max_m_s2)
                }
            };
            let sol = steering::solve(&c.planar, &target, &thrust, guess, STEERING_ITERATIONS);
            g.steering = Some(sol);
            let x = sol.radial_component(0.0).asin();
            if sol.t_go_s < TERMINAL_TIME_S {
                g.frozen_pitch_rad = Some(x);
            }
            x
        }
    };
    // Keep the angle of attack inside its limits while the air still matters.
    let (lo, hi) = laws::alpha_range_rad(&p, &c.air);
    let pitch = if c.air.q_pa > p.blend_low_dynamic_pressure_pa {
        pitch.clamp(c.air.gamma_rad + lo, c.air.gamma_rad + hi)
    } else {
        pitch
    };
    // Fractional last step: the throttle that leaves no speed to gain at the next step.
    let left = ascent_dv_next(g, c, inp);
    let per_unit = c.full_accel_m_s2 * step_s * pitch.cos().max(0.1);
    let throttle = floor::burn_end_throttle(base, left, per_unit, inp.min_throttle);
    (pitch, throttle)
}
