//! The closures' warm start: where the search for a closure's unknown begins (the previous
//! roots extrapolated, with the previous root's slope), Newton's step from there, and the
//! record of the duct solutions tried ([`super::cycle`]).

use super::duct::DuctSolution;

/// Iteration cap of the bracketed search near the guess (Brent needs about 10–40 here).
const MAX_ITER: usize = 100;

/// Half-width of the first bracket around a warm start, relative to it: a 0.02 s macro step
/// moves the unknowns by 1e-4–1e-3 of their value; brent_near doubles it as needed.
const WARM_STEP: f64 = 1e-4;

/// Where a closure's search starts: the previous call's unknown, or the linear extrapolation
/// of the last two, with the half-width of the first bracket.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hint {
    /// The first guess.
    pub guess: f64,
    /// Half-width of the first bracket around it.
    pub step: f64,
    /// The residual's slope at the previous call's root, when known: the first step is then
    /// Newton's ([`crate::numerics::newton_near`]).
    pub slope: Option<f64>,
}

impl Hint {
    /// From the last unknown and the one before it (same phase, consecutive calls): the
    /// extrapolation u₁ + (u₁ − u₀), searched within a tenth of the last change (the
    /// unknowns move smoothly along a trajectory; brent_near widens the bracket as needed).
    pub fn from_history(last: f64, before: Option<f64>, slope: Option<f64>) -> Self {
        match before {
            Some(u0) if (last - u0).abs() < 1e-2 * last.abs() => Hint {
                guess: 2.0 * last - u0,
                step: (0.1 * (last - u0).abs()).max(1e-9 * last.abs()),
                slope,
            },
            _ => Hint {
                guess: last,
                step: WARM_STEP * last.abs(),
                slope,
            },
        }
    }
}

/// The root of `residual` near `hint` within `[lo, hi]` when a hint is given: Newton's steps
/// from the previous slope first ([`crate::numerics::newton_near`]), then a sign change
/// searched near the guess. `None` sends the caller to its full-bracket search.
///
/// The extrapolated guess is within about 1e-7 of the root on a smooth trajectory and the
/// slope changes by about 1e-3 between macro steps, so one Newton step lands within about
/// 1e-10: two or three duct solutions where a bracket and Brent took five to seven. The
/// closures' residuals are non-negative where the duct has a solution (below the choking
/// limit), so the root is taken on that side ([`crate::numerics::Side::NonNegative`]) and its
/// solution is one already solved.
pub(super) fn near_root(
    residual: &mut impl FnMut(f64) -> f64,
    hint: Option<Hint>,
    lo: f64,
    hi: f64,
    tol: f64,
) -> Option<f64> {
    let h = hint.filter(|h| h.guess > lo && h.guess < hi)?;
    let newton = |m: f64| {
        crate::numerics::newton_near(
            &mut *residual,
            h.guess,
            m,
            lo,
            hi,
            tol,
            0.0,
            crate::numerics::WARM_START_POINTS,
            crate::numerics::Side::NonNegative,
        )
    };
    if let Some(r) = h.slope.and_then(newton) {
        return Some(r.x);
    }
    let r = crate::numerics::brent_near(residual, h.guess, h.step, lo, hi, tol, MAX_ITER);
    r.ok().map(|r| r.x)
}

/// The duct solutions a closure has tried: the residual at each unknown and the last
/// solution the duct had, so that the root's own solution is not solved again, and the
/// residual's slope at the root can be handed to the next call.
#[derive(Default)]
pub(super) struct Tried {
    trail: crate::numerics::Trail,
    last_ok: Option<(f64, DuctSolution)>,
}

impl Tried {
    /// Records the residual `r` at `x` with its solution, and returns `r`.
    pub(super) fn record(&mut self, x: f64, r: f64, duct: Option<DuctSolution>) -> f64 {
        if let Some(d) = duct {
            self.last_ok = Some((x, d));
        }
        self.trail.push(x, r)
    }

    /// The solution tried at exactly `x`, if it is the last one the duct had.
    pub(super) fn solution_at(&self, x: f64) -> Option<DuctSolution> {
        self.last_ok.filter(|(xi, _)| *xi == x).map(|(_, d)| d)
    }

    /// The residual's slope at `x` ([`crate::numerics::Trail::slope_at`]).
    pub(super) fn slope_at(&self, x: f64, min_gap: f64) -> Option<f64> {
        self.trail.slope_at(x, min_gap)
    }
}
