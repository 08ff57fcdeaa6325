//! The approach to M = 1 integrated in u = M² (the module doc of [`super`]): to the choke,
//! to the duct's end on the way, or back to x where the drivers turn away from M = 1.

use super::{
    error_norm, next_step, rates_u, too_many, DuctEnd, DuctModel, Frame, MAX_STEPS,
    MIN_STEP_FRACTION, N,
};
use crate::gasdynamics::dopri::{self, Step, Vector};
use crate::gasdynamics::error::GasdynError;

/// How an approach to M = 1 in u = M² ended.
pub(super) enum Approach {
    /// The flow choked, or the duct ended on the way.
    End(DuctEnd),
    /// The drivers stopped pushing M toward 1 at this `(x, ln(M², p, …))`: continue in x.
    TurnedAway(f64, Vector),
}

/// The approach to M = 1 in u = M² from `(x, y)`.
pub(super) fn sonic_approach(
    model: &mut impl DuctModel,
    frame: &Frame,
    x: f64,
    y: &Vector,
    x_end_m: f64,
    length: f64,
    rel_tol: f64,
) -> Result<Approach, GasdynError> {
    let mut u = y[0].exp();
    let mut z = *y;
    z[0] = x;
    let to_state = |u: f64, z: &Vector| frame.state_u(u, z);
    let mut scale = [1.0; N];
    scale[0] = length.max(f64::MIN_POSITIVE);
    let back = |u: f64, z: &Vector| {
        let mut w = *z;
        w[0] = u.ln();
        Approach::TurnedAway(z[0], w)
    };
    let Some(mut k1) = rates_u(model, frame, u, &z) else {
        return Ok(back(u, &z));
    };
    let mut h = 0.25 * (1.0 - u);
    for _ in 0..MAX_STEPS {
        let mut f = |t: f64, v: &Vector| rates_u(model, frame, t, v);
        let remaining = 1.0 - u;
        let landing = h.abs() >= remaining.abs();
        let h_try = if landing { remaining } else { h };
        if h_try.abs() < MIN_STEP_FRACTION * remaining.abs().max(f64::EPSILON) {
            return Ok(back(u, &z));
        }
        let Some(s) = dopri::step(&mut f, u, &z, &k1, h_try) else {
            h = 0.5 * h_try;
            continue;
        };
        let err = error_norm(&s.error, &scale, rel_tol);
        if err > 1.0 {
            h = next_step(h_try, err);
            continue;
        }
        if s.y[0] > x_end_m {
            // The duct ends inside this step: the partial step that reaches x_end.
            let (hh, last) =
                partial_step_to(&mut f, u, &z, &k1, h_try, s.y[0], x_end_m).ok_or(too_many(x))?;
            let mut end = last.y;
            end[0] = x_end_m;
            return Ok(Approach::End(DuctEnd::Exit(to_state(u + hh, &end))));
        }
        if landing {
            let state = to_state(1.0, &s.y);
            return Ok(Approach::End(DuctEnd::Choked { x_m: s.y[0], state }));
        }
        u += h_try;
        z = s.y;
        model.accepted(&to_state(u, &z));
        k1 = s.rate;
        h = next_step(h_try, err);
    }
    Err(too_many(x))
}

/// The partial step in u from `(u, z)` (rate `k1`) that ends at x = `x_end`, inside the full
/// step `h_full` that ended at `x_full` > `x_end`: Newton's method on the step length, with
/// the slope dx/du of each trial step's own end (its last stage, `Step::rate`), kept inside
/// the bracket (bisection where a Newton step leaves it). x(h) is the step's fifth-order
/// solution, smooth in h; from the linear guess three to six trial steps land on x_end to the
/// last bit (measured along q = 50 kPa at M 4; Brent took eight to twelve, each a full step of
/// six rate evaluations).
fn partial_step_to(
    f: &mut impl FnMut(f64, &Vector) -> Option<Vector>,
    u: f64,
    z: &Vector,
    k1: &Vector,
    h_full: f64,
    x_full: f64,
    x_end: f64,
) -> Option<(f64, Step)> {
    let tol = 1e-15 * h_full.abs();
    let (mut lo, mut hi) = (0.0, h_full);
    let mut h = h_full * (x_end - z[0]) / (x_full - z[0]);
    for _ in 0..200 {
        let p = dopri::step(&mut *f, u, z, k1, h)?;
        let g = p.y[0] - x_end;
        if g == 0.0 {
            return Some((h, p));
        }
        // x grows along the step whichever way u goes (up from subsonic, down from
        // supersonic): a positive g lies beyond x_end, toward h_full.
        if g > 0.0 {
            hi = h;
        } else {
            lo = h;
        }
        let newton = h - g / p.rate[0];
        let next = if (newton - lo) * (newton - hi) < 0.0 {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - h).abs() <= tol || (hi - lo).abs() <= tol {
            return Some((h, p));
        }
        h = next;
    }
    None
}
