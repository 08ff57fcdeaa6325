//! Closed-loop exoatmospheric steering: the linear-tangent law in the form of Powered
//! Explicit Guidance (PEG), solved again every step from the current state.
//!
//! The thrust direction's radial component is f_r(t) = A + B t + C(t), where
//! C = (μ/r² − v_t²/r)/a cancels gravity less the centrifugal term, so the radial motion is
//! r̈ = a (A + B t) and A, B follow from two linear equations in the thrust integrals
//! b_n = ∫₀ᵀ a tⁿ dt, c_n = T b_n − b_{n+1}:
//!
//! b₀ A + b₁ B = v_r,T − v_r,    c₀ A + c₁ B = r_T − r − v_r T.
//!
//! The time to go T is solved by Newton's method on the angular momentum,
//! Δh(T) = ∫₀ᵀ r a √(1 − f_r²) dt = r_T v_t,T − r v_t, with C varying linearly over the burn.
//! Sources: Jaggers, "An explicit solution to the exoatmospheric powered flight guidance and
//! trajectory optimization problem for rocket propelled vehicles", AIAA 77-1051 (1977);
//! McHenry, Brand, Long, Cockrell & Thibodeau, "Space Shuttle ascent guidance, navigation and
//! control", J. Astronaut. Sci. 27 (1979); the linear-tangent law is the optimal steering of
//! Bryson & Ho, *Applied Optimal Control* (1975), §2.7.
//!
//! Unlike the textbook PEG, the acceleration profile is the vehicle's: constant thrust until
//! the axial load limit, then constant acceleration (throttled), with closed-form integrals.

use super::conic::PlanarState;
use crate::dynamics::earth::GM_M3_S2;
use serde::{Deserialize, Serialize};

/// Thrust acceleration over the rest of the burn: constant thrust (mass flow a₀ m₀ / v_e)
/// until the acceleration reaches `a_max`, then constant acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrustProfile {
    /// Acceleration now at full throttle (m/s²).
    pub a0_m_s2: f64,
    /// Effective exhaust speed Isp g₀ (m/s).
    pub exhaust_speed_m_s: f64,
    /// Acceleration limit (m/s²).
    pub a_max_m_s2: f64,
}

impl ThrustProfile {
    fn tau_s(&self) -> f64 {
        self.exhaust_speed_m_s / self.a0_m_s2
    }

    /// Time at which the acceleration limit is reached (s).
    pub fn limit_time_s(&self) -> f64 {
        if self.a0_m_s2 >= self.a_max_m_s2 {
            0.0
        } else {
            self.tau_s() * (1.0 - self.a0_m_s2 / self.a_max_m_s2)
        }
    }

    /// The acceleration at `t` s from now (m/s²).
    pub fn accel_m_s2(&self, t_s: f64) -> f64 {
        if t_s < self.limit_time_s() {
            self.a0_m_s2 / (1.0 - t_s / self.tau_s())
        } else {
            self.a_max_m_s2
        }
    }

    /// The integrals b₀, b₁, b₂ of a tⁿ over [0, T].
    pub fn moments(&self, t_go_s: f64) -> [f64; 3] {
        let t1 = self.limit_time_s();
        let s = t_go_s.min(t1);
        let (ve, tau) = (self.exhaust_speed_m_s, self.tau_s());
        let mut b = [0.0; 3];
        if s > 0.0 {
            b[0] = -ve * (1.0 - s / tau).ln();
            b[1] = b[0] * tau - ve * s;
            b[2] = b[1] * tau - ve * s * s / 2.0;
        }
        if t_go_s > t1 {
            let a = self.accel_m_s2(t_go_s);
            b[0] += a * (t_go_s - t1);
            b[1] += a * (t_go_s.powi(2) - t1.powi(2)) / 2.0;
            b[2] += a * (t_go_s.powi(3) - t1.powi(3)) / 3.0;
        }
        b
    }
}

/// The state to reach at cutoff.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BurnoutTarget {
    /// Radius (m).
    pub r_m: f64,
    /// Radial speed (m/s).
    pub v_r_m_s: f64,
    /// Horizontal speed (m/s).
    pub v_t_m_s: f64,
}

/// One steering solution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SteeringSolution {
    /// Constant term of the radial thrust component.
    pub a: f64,
    /// Its rate (1/s).
    pub b: f64,
    /// Gravity term now.
    pub c0: f64,
    /// Gravity term at cutoff.
    pub c_t: f64,
    /// Time to go (s).
    pub t_go_s: f64,
    /// Newton iterations used.
    pub iterations: u32,
}

impl SteeringSolution {
    /// The radial component of the thrust direction `t_s` after the solution, in [−1, 1].
    pub fn radial_component(&self, t_s: f64) -> f64 {
        let c = self.c0 + (self.c_t - self.c0) * (t_s / self.t_go_s).min(1.0);
        (self.a + self.b * t_s + c).clamp(-1.0, 1.0)
    }
}

/// Five-point Gauss–Legendre nodes and weights on [−1, 1] (Abramowitz & Stegun, table 25.4).
const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

fn integrate(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    if hi <= lo {
        return 0.0;
    }
    let (m, h) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
    GL5.iter().map(|&(x, w)| w * f(m + h * x)).sum::<f64>() * h
}

/// Solves A, B and T from the state, the target and the thrust profile, starting from the
/// time-to-go guess `t_go_guess_s`; at most `max_iterations` Newton steps.
pub fn solve(
    s: &PlanarState,
    target: &BurnoutTarget,
    thrust: &ThrustProfile,
    t_go_guess_s: f64,
    max_iterations: u32,
) -> SteeringSolution {
    let mu = GM_M3_S2;
    let dh_req = target.r_m * target.v_t_m_s - s.r_m * s.v_t_m_s;
    let c0 = (mu / (s.r_m * s.r_m) - s.v_t_m_s * s.v_t_m_s / s.r_m) / thrust.a0_m_s2;
    let mut t = t_go_guess_s.clamp(1.0, 3000.0);
    let mut sol = SteeringSolution {
        a: 0.0,
        b: 0.0,
        c0,
        c_t: 0.0,
        t_go_s: t,
        iterations: 0,
    };
    for k in 0..max_iterations.max(1) {
        let [b0, b1, b2] = thrust.moments(t);
        let (cc0, cc1) = (t * b0 - b1, t * b1 - b2);
        let det = b0 * cc1 - b1 * cc0;
        let dvr = target.v_r_m_s - s.v_r_m_s;
        let dr = target.r_m - s.r_m - s.v_r_m_s * t;
        let (a, b) = if det.abs() > 1e-12 {
            ((cc1 * dvr - b1 * dr) / det, (b0 * dr - cc0 * dvr) / det)
        } else {
            (0.0, 0.0)
        };
        let a_t = thrust.accel_m_s2(t);
        let c_t =
            (mu / (target.r_m * target.r_m) - target.v_t_m_s * target.v_t_m_s / target.r_m) / a_t;
        sol = SteeringSolution {
            a,
            b,
            c0,
            c_t,
            t_go_s: t,
            iterations: k + 1,
        };
        let f_theta = |x: f64| (1.0 - sol.radial_component(x).powi(2)).max(0.0).sqrt();
        let r_at = |x: f64| s.r_m + (target.r_m - s.r_m) * x / t;
        let g = |x: f64| r_at(x) * thrust.accel_m_s2(x) * f_theta(x);
        let t1 = thrust.limit_time_s().min(t);
        let dh = integrate(g, 0.0, t1) + integrate(g, t1, t);
        let slope = (target.r_m * a_t * f_theta(t)).max(1e-3 * target.r_m * a_t);
        let dt = ((dh_req - dh) / slope).clamp(-0.5 * t, 0.5 * t + 10.0);
        t = (t + dt).clamp(1.0, 3000.0);
        if dt.abs() < 1e-4 {
            break;
        }
    }
    sol.t_go_s = t;
    sol
}
