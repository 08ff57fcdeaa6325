//! A warm root: Newton's step from a guess with a slope carried over from a neighbouring
//! problem, then secant steps, for roots that move little between calls (the engine's
//! closures and its burner exit along a trajectory). It brackets nothing; when it does not
//! converge in a few points the caller falls back to [`super::brent_near`].

use super::Root;

/// Points a warm start gives [`newton_near`] before its caller brackets: the guess, one
/// Newton step, and two more for a step that lands on the wrong side or a slope that has
/// moved. From a guess and slope carried over one macro step (the engine's closures, its
/// burner exit and its ejector match) two or three suffice; a fourth failing means the root
/// has moved too far for the warm start, and bracketing is cheaper than more steps.
pub const WARM_START_POINTS: usize = 4;

/// Which tried point may be returned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Any point within the tolerance of the root.
    Any,
    /// Only a point where `f ≥ 0` (the side where the caller's model has a solution); a
    /// step that ends within the tolerance on the other side aims a quarter of the
    /// tolerance inside this one.
    NonNegative,
}

/// The first tried point `x` in `(lo, hi)` that the local linear estimate puts within `tol`
/// of a root of `f` (|f(x)/f'| < tol, f' the latest secant slope, or `slope` before there
/// is one) or where |f(x)| ≤ `ftol` (the rounding level of `f`: near a flat root its noise
/// over the slope can exceed `tol`), and that lies on `side`, trying at most `max_points`
/// points from `guess`;
/// `None` when none does, at a non-finite `f`, at a zero slope or at a step out of
/// `(lo, hi)`.
///
/// The secant replaces the slope only between points more than `10 tol` apart, where the
/// rounding of `f` does not dominate the difference. `Root::iterations` is the number of
/// points tried.
///
/// ```
/// use arcc::numerics::{newton_near, Side};
/// // √2 from 1.4 with the slope 2.8: Newton's quadratic convergence, five points (the last one confirms).
/// let r = newton_near(|x: f64| x * x - 2.0, 1.4, 2.8, 0.0, 2.0, 1e-12, 0.0, 6, Side::Any).unwrap();
/// assert!((r.x - std::f64::consts::SQRT_2).abs() < 1e-12 && r.iterations <= 5, "{r:?}");
/// ```
#[allow(clippy::too_many_arguments)]
pub fn newton_near(
    mut f: impl FnMut(f64) -> f64,
    guess: f64,
    slope: f64,
    lo: f64,
    hi: f64,
    tol: f64,
    ftol: f64,
    max_points: usize,
    side: Side,
) -> Option<Root> {
    let mut slope = slope;
    let mut x = guess;
    let mut last: Option<(f64, f64)> = None;
    for n in 1..=max_points {
        if !(x > lo && x < hi) {
            return None;
        }
        let y = f(x);
        if !y.is_finite() {
            return None;
        }
        if let Some((x0, y0)) = last.filter(|(x0, _)| (x - x0).abs() > 10.0 * tol) {
            slope = (y - y0) / (x - x0);
        }
        if !(slope.is_finite() && slope != 0.0) {
            return None;
        }
        let dx = -y / slope;
        if (dx.abs() < tol || y.abs() <= ftol) && (side == Side::Any || y >= 0.0) {
            return Some(Root { x, iterations: n });
        }
        last = Some((x, y));
        x += match side {
            Side::Any => dx,
            Side::NonNegative => dx + 0.25 * tol * slope.signum(),
        };
    }
    None
}

/// The last points a root search tried (up to eight), for the slope at its root: the next
/// search's Newton step ([`newton_near`]). Brent's last two points are within its tolerance
/// of each other, too close for a slope, so the slope takes the nearest point to the root
/// and the nearest one at least `min_gap` from it.
#[derive(Clone, Copy, Debug, Default)]
pub struct Trail {
    points: [(f64, f64); 8],
    len: usize,
}

impl Trail {
    /// Records `f(x) = y`; returns `y`.
    pub fn push(&mut self, x: f64, y: f64) -> f64 {
        self.points[self.len % 8] = (x, y);
        self.len += 1;
        y
    }

    /// The slope at `x` from the tried point nearest it and the nearest one more than
    /// `min_gap` from that (finite values only), if it is finite and not zero.
    pub fn slope_at(&self, x: f64, min_gap: f64) -> Option<f64> {
        let pts = &self.points[..self.len.min(8)];
        let near = |skip: &dyn Fn(f64) -> bool| {
            pts.iter()
                .filter(|(xi, yi)| yi.is_finite() && !skip(*xi))
                .min_by(|a, b| (a.0 - x).abs().total_cmp(&(b.0 - x).abs()))
                .copied()
        };
        let (x0, y0) = near(&|_| false)?;
        let (x1, y1) = near(&|xi| (xi - x0).abs() <= min_gap)?;
        let m = (y1 - y0) / (x1 - x0);
        (m.is_finite() && m != 0.0).then_some(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converges_from_a_good_slope_in_few_points() {
        let mut n = 0;
        let f = |x: f64| {
            n += 1;
            x.exp() - 3.0
        };
        let r = newton_near(f, 1.1, 3.0, 0.0, 10.0, 1e-13, 0.0, 8, Side::Any).unwrap();
        assert!((r.x - 3f64.ln()).abs() < 1e-13, "{r:?}");
        assert!(n <= 5, "{n} points");
    }

    #[test]
    fn non_negative_side_is_respected() {
        // Increasing f: the accepted point lies at or right of the root; decreasing f: at or
        // left of it.
        let root = 0.7;
        for (sign, guess) in [(1.0, 0.5), (-1.0, 0.9)] {
            let f = |x: f64| sign * (x - root);
            let r = newton_near(f, guess, sign, 0.0, 1.0, 1e-9, 0.0, 6, Side::NonNegative).unwrap();
            assert!(
                sign * (r.x - root) >= 0.0 && (r.x - root).abs() < 1e-9,
                "{r:?}"
            );
        }
    }

    #[test]
    fn trail_slope_skips_points_too_close() {
        let mut t = Trail::default();
        for x in [0.0, 1.0, 2.0, 2.0 + 1e-12] {
            t.push(x, x * x);
        }
        // Nearest to 2 is 2 + 1e-12; the nearest point more than 1e-6 from it is 1.0.
        let m = t.slope_at(2.0, 1e-6).unwrap();
        assert!((m - 3.0).abs() < 1e-9, "{m}");
        // Nine points: the first one has left the trail.
        for x in [3.0, 4.0, 5.0, 6.0, 7.0] {
            t.push(x, x * x);
        }
        assert!(t.points.iter().all(|p| p.0 != 0.0));
    }

    #[test]
    fn a_residual_at_its_rounding_level_is_a_root() {
        // Flat root: f = 1e-6 (x − 1)² − 1e-12 has the root 1.001, slope 2e-9 there. A noise
        // of ±1e-18 (alternating) over that slope is 5e-10 in x, above tol = 1e-12, so only
        // ftol ends the search.
        let noisy = || {
            let mut n = 0;
            move |x: f64| {
                n += 1;
                1e-6 * (x - 1.0) * (x - 1.0) - 1e-12 + if n % 2 == 0 { 1e-18 } else { -1e-18 }
            }
        };
        assert!(newton_near(noisy(), 1.001, 2e-9, 1.0, 2.0, 1e-12, 0.0, 6, Side::Any).is_none());
        let r = newton_near(noisy(), 1.001, 2e-9, 1.0, 2.0, 1e-12, 1e-17, 6, Side::Any).unwrap();
        assert!((r.x - 1.001).abs() < 1e-8, "{r:?}");
    }

    #[test]
    fn gives_up_instead_of_wandering() {
        // No root, a step out of the interval, a non-finite value, too few points.
        assert!(newton_near(
            |x| x * x + 1.0,
            0.5,
            1.0,
            -1.0,
            1.0,
            1e-12,
            0.0,
            20,
            Side::Any
        )
        .is_none());
        assert!(newton_near(|x| x - 5.0, 0.5, 1.0, 0.0, 1.0, 1e-12, 0.0, 20, Side::Any).is_none());
        assert!(newton_near(
            |x: f64| x.ln(),
            0.5,
            -1.0,
            -1.0,
            3.0,
            1e-12,
            0.0,
            20,
            Side::Any
        )
        .is_none());
        assert!(newton_near(
            |x: f64| x.exp() - 3.0,
            0.0,
            0.1,
            -9.0,
            9.0,
            1e-14,
            0.0,
            2,
            Side::Any
        )
        .is_none());
    }
}
