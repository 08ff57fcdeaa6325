//! The generalized one-dimensional duct: the influence-coefficient system
//! ([`mod@super::influence`], Shapiro 1953 Table 8.1) integrated along x, with choking reported as
//! a value.
//!
//! The integrated variables are logarithms, `y = ln(M², p, T, V, A, ṁ, γ, W)`, whose rates
//! per metre are the dependent differentials of the drivers a [`DuctModel`] gives at each
//! state (dA/A, dm/m, dγ/γ and dW/W are drivers themselves). The integrator is the
//! Dormand–Prince 5(4) pair with the usual step control (Hairer, Nørsett & Wanner, *Solving
//! ODEs I*, §II.4): the error of each logarithm, an absolute error that is a relative error of
//! the variable, is kept below `rel_tol` per step; the step grows at most 5× and shrinks at
//! most 5× (safety factor 0.9).
//!
//! **The sonic point.** The rates carry `1/(1 − M²)` and are infinite at M = 1: a flow driven
//! toward it chokes there and cannot be continued in x. The integrator never evaluates the
//! rates on the far side of M = 1:
//!
//! * in x, a trial step whose stages cross M² = 1, or come closer to it than
//!   `|1 − M²| < SONIC_BAND / 2`, is rejected and halved;
//! * once `|1 − M²| < SONIC_BAND` (0.3) with the drivers pushing M toward 1, the independent
//!   variable becomes `u = M²` itself: `dy/du = [(1 − M²) dy/dx] / [(1 − M²) dM²/dx]`, both
//!   finite at M = 1 ([`InfluenceCoefficients::times_one_minus_m2`]), with x integrated as
//!   one more variable, `dx/du = (1 − M²)/(M² N)` where `N = (1 − M²) d ln M²/dx`. The last
//!   step lands on u = 1 exactly, and [`DuctEnd::Choked`] reports x there and the sonic state.
//!   If the duct ends first, the step that reaches `x_end` is found by Brent's method.
//!
//! ```
//! use arcc::gasdynamics::duct::{integrate_duct, DuctEnd, DuctState};
//! use arcc::gasdynamics::Drivers;
//! // Air at M 0.5 in a duct with 4f/D = 0.1 per metre chokes after 4fL*/D / 0.1 = 10.69 m.
//! let start = DuctState::new(0.0, 0.5, 1e5, 300.0, 0.01, 1.4, 0.028_964_4);
//! let mut friction = |_: &DuctState| Drivers { friction: 0.1, ..Drivers::default() };
//! match integrate_duct(start, 20.0, &mut friction, 1e-10).unwrap() {
//!     DuctEnd::Choked { x_m, .. } => assert!((x_m - 10.691).abs() < 1e-3),
//!     DuctEnd::Exit(_) => panic!("must choke"),
//! }
//! ```

mod sonic;

use super::dopri::{self, Vector, N};
use super::error::GasdynError;
use super::influence::{Drivers, InfluenceCoefficients};
use crate::constants::R_UNIVERSAL_J_MOL_K;
use crate::numerics::RootError;
use serde::Serialize;
use sonic::{sonic_approach, Approach};

/// Width of the band `|1 − M²| <` this in which the approach to M = 1 is integrated in M², where
/// x(M²) and the logarithms are smooth: 0.3 halves the rate evaluations to choking against 0.05
/// (170 instead of 300 for a Fanno duct at `rel_tol` 1e-6, measured), for flows pushed to M = 1.
pub const SONIC_BAND: f64 = 0.3;
/// Most steps, accepted or not, before giving up (a smooth duct takes tens); the smallest, as a
/// fraction of the length (or of `|1 − M²|` in the sonic band). err = 0 steps up 5× (clamp).
const MAX_STEPS: usize = 100_000;
const MIN_STEP_FRACTION: f64 = 1e-14;

/// The flow state at one station of the duct.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DuctState {
    /// Station, m.
    pub x_m: f64,
    /// Mach number.
    pub mach: f64,
    /// Static pressure, Pa.
    pub p_pa: f64,
    /// Static temperature, K.
    pub t_k: f64,
    /// Flow speed, m/s.
    pub v_m_s: f64,
    /// Cross-section, m².
    pub area_m2: f64,
    /// Mass flow, kg/s.
    pub mass_flow_kg_s: f64,
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Molar mass, kg/mol.
    pub molar_mass_kg_mol: f64,
}

impl DuctState {
    /// A consistent state from Mach, p, T, area, γ and W: `V = M sqrt(γ R T / W)` and
    /// `ṁ = ρ V A` with `ρ = p W / (R T)`.
    pub fn new(
        x_m: f64,
        mach: f64,
        p_pa: f64,
        t_k: f64,
        area_m2: f64,
        gamma: f64,
        molar_mass_kg_mol: f64,
    ) -> Self {
        let r = R_UNIVERSAL_J_MOL_K / molar_mass_kg_mol;
        let v = mach * (gamma * r * t_k).sqrt();
        DuctState {
            x_m,
            mach,
            p_pa,
            t_k,
            v_m_s: v,
            area_m2,
            mass_flow_kg_s: p_pa / (r * t_k) * v * area_m2,
            gamma,
            molar_mass_kg_mol,
        }
    }

    fn logs(&self) -> Vector {
        [
            (self.mach * self.mach).ln(),
            self.p_pa.ln(),
            self.t_k.ln(),
            self.v_m_s.ln(),
            self.area_m2.ln(),
            self.mass_flow_kg_s.ln(),
            self.gamma.ln(),
            self.molar_mass_kg_mol.ln(),
        ]
    }
}

/// The start: the logarithms are taken back as `X = X0 exp(y − ln X0)`, exact without drivers.
struct Frame {
    start: DuctState,
    logs: Vector,
}

impl Frame {
    fn new(start: DuctState) -> Self {
        Frame {
            logs: start.logs(),
            start,
        }
    }

    fn state(&self, x_m: f64, y: &Vector) -> DuctState {
        let (s, l) = (&self.start, &self.logs);
        let at = |i: usize| (y[i] - l[i]).exp();
        DuctState {
            x_m,
            mach: s.mach * (0.5 * (y[0] - l[0])).exp(),
            p_pa: s.p_pa * at(1),
            t_k: s.t_k * at(2),
            v_m_s: s.v_m_s * at(3),
            area_m2: s.area_m2 * at(4),
            mass_flow_kg_s: s.mass_flow_kg_s * at(5),
            gamma: s.gamma * at(6),
            molar_mass_kg_mol: s.molar_mass_kg_mol * at(7),
        }
    }

    /// The state at `u = M²` with `z = (x, ln p, ln T, …)`.
    fn state_u(&self, u: f64, z: &Vector) -> DuctState {
        let mut w = *z;
        w[0] = u.ln();
        let mut s = self.state(z[0], &w);
        s.mach = u.sqrt();
        s
    }
}

/// What drives the flow: the [`Drivers`] per metre of x at a state.
pub trait DuctModel {
    /// The drivers (dA/A, heat, friction, dm/m, dW/W, dγ/γ) per metre at the state `s`: a
    /// function of `s` alone (the integrator reuses a step's last stage as the next step's
    /// first, so a rate that depended on the calls before it would be read stale).
    fn rates(&mut self, s: &DuctState) -> Drivers;
    /// Called with the start and each accepted station, in order (a profile's recorder).
    fn accepted(&mut self, _: &DuctState) {}
}

/// Any closure of the state is a model.
impl<F: FnMut(&DuctState) -> Drivers> DuctModel for F {
    fn rates(&mut self, s: &DuctState) -> Drivers {
        self(s)
    }
}

/// Where the integration ended.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum DuctEnd {
    /// The flow reached the end of the duct; its state there.
    Exit(DuctState),
    /// The flow reached M = 1 at `x_m`, before the end; the sonic state there.
    Choked {
        /// Where the flow choked, m.
        x_m: f64,
        /// The state at that point (M = 1).
        state: DuctState,
    },
}

/// The rates in x, `d ln(M², p, T, V, A, ṁ, γ, W)/dx`.
fn rates_x(model: &mut impl DuctModel, frame: &Frame, x: f64, y: &Vector) -> Vector {
    let s = frame.state(x, y);
    let d = model.rates(&s);
    let r = InfluenceCoefficients::at(s.mach, s.gamma).apply(&d);
    [
        r.mach2,
        r.pressure,
        r.temperature,
        r.velocity,
        d.area,
        d.mass,
        d.gamma,
        d.molecular_weight,
    ]
}

/// The rates in u = M² of `(x, ln p, ln T, ln V, ln A, ln ṁ, ln γ, ln W)`, or `None` where
/// the drivers do not push M toward 1.
fn rates_u(model: &mut impl DuctModel, frame: &Frame, u: f64, z: &Vector) -> Option<Vector> {
    let s = frame.state_u(u, z);
    let d = model.rates(&s);
    let n = InfluenceCoefficients::times_one_minus_m2(s.mach, s.gamma).apply(&d);
    if !(n.mach2 > 0.0 && n.mach2.is_finite()) {
        return None;
    }
    let inv = 1.0 / (u * n.mach2);
    let one_m = 1.0 - u;
    Some([
        one_m * inv,
        n.pressure * inv,
        n.temperature * inv,
        n.velocity * inv,
        one_m * d.area * inv,
        one_m * d.mass * inv,
        one_m * d.gamma * inv,
        one_m * d.molecular_weight * inv,
    ])
}

/// The error norm of a step: the largest error over its scale, relative to `rel_tol`.
fn error_norm(error: &Vector, scale: &Vector, rel_tol: f64) -> f64 {
    (0..N).fold(0.0f64, |acc, i| {
        acc.max(error[i].abs() / (scale[i] * rel_tol))
    })
}

fn next_step(h: f64, err: f64) -> f64 {
    h * (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
}

fn too_many(x_m: f64) -> GasdynError {
    GasdynError::Numerics(RootError::NotConverged {
        x: x_m,
        residual: f64::NAN,
        iterations: MAX_STEPS,
    })
}

/// Integrates the duct from `start` to `x_end_m` under `model` to `rel_tol` per step on each
/// variable (module doc): the exit state, or the choking point if M reaches 1 first (at once
/// from a start at M = 1).
pub fn integrate_duct(
    start: DuctState,
    x_end_m: f64,
    model: &mut impl DuctModel,
    rel_tol: f64,
) -> Result<DuctEnd, GasdynError> {
    let length = x_end_m - start.x_m;
    let frame = Frame::new(start);
    let y0 = frame.logs;
    if !(length >= 0.0 && y0.iter().all(|v| v.is_finite()) && rel_tol > 0.0) {
        return Err(GasdynError::OutOfRange {
            what: "duct start (needs x_end ≥ x, positive finite state, rel_tol > 0)",
            value: length,
        });
    }
    let (mut x, mut y) = (start.x_m, y0);
    model.accepted(&start);
    let mut h = 0.01 * length;
    let mut steps = 0;
    // The rate at the start of the next step: the last stage of the accepted one (the pair is
    // first-same-as-last, and the rates depend on the state alone), else evaluated.
    let mut fsal: Option<Vector> = None;
    while x < x_end_m {
        let one_m = 1.0 - y[0].exp();
        if one_m.abs() < 1e-15 {
            return Ok(DuctEnd::Choked {
                x_m: x,
                state: frame.state(x, &y),
            });
        }
        let k1 = fsal.take().unwrap_or_else(|| rates_x(model, &frame, x, &y));
        if one_m.abs() < SONIC_BAND && k1[0] * one_m > 0.0 {
            match sonic_approach(model, &frame, x, &y, x_end_m, length, rel_tol)? {
                Approach::End(end) => return Ok(end),
                Approach::TurnedAway(x_new, y_new) if x_new > x => {
                    (x, y) = (x_new, y_new);
                    continue;
                }
                Approach::TurnedAway(..) => {}
            }
        }
        // A step in x that must not approach M = 1 within half the band.
        let sign = one_m.signum();
        let mut guarded = |t: f64, v: &Vector| {
            let d = 1.0 - v[0].exp();
            let closer = d.abs() < 0.5 * SONIC_BAND && d.abs() < one_m.abs();
            if d * sign <= 0.0 || closer {
                return None;
            }
            let r = rates_x(model, &frame, t, v);
            r.iter().all(|q| q.is_finite()).then_some(r)
        };
        loop {
            steps += 1;
            if steps > MAX_STEPS || h < MIN_STEP_FRACTION * length {
                return Err(too_many(x));
            }
            let h_try = h.min(x_end_m - x);
            match dopri::step(&mut guarded, x, &y, &k1, h_try) {
                Some(s) => {
                    let err = error_norm(&s.error, &[1.0; N], rel_tol);
                    if err <= 1.0 {
                        x = if h_try == x_end_m - x {
                            x_end_m
                        } else {
                            x + h_try
                        };
                        y = s.y;
                        fsal = Some(s.rate);
                        model.accepted(&frame.state(x, &y));
                        h = next_step(h_try, err);
                        break;
                    }
                    h = next_step(h_try, err);
                }
                None => h = 0.5 * h_try,
            }
        }
    }
    Ok(DuctEnd::Exit(frame.state(x_end_m, &y)))
}
