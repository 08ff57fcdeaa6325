//! Brent's method for a root of a scalar function on a bracket (R. P. Brent, *Algorithms for
//! Minimization without Derivatives*, Prentice-Hall 1973, ch. 4, procedure `zero`): inverse
//! quadratic interpolation and secant steps, safeguarded by bisection, so that the bracket
//! always shrinks and convergence is guaranteed in at most about (log2((b−a)/tol))² steps.
//!
//! The stopping test is Brent's: the bracket half-width `|c − b|/2` is at most
//! `tol1 = 2 ε |b| + tol/2` (ε the machine epsilon), or `f(b) = 0`. With `tol = 0` the root is
//! found to the last few ulps of `x`.
//!
//! ```
//! let r = arcc::numerics::brent(|x| x * x - 2.0, 0.0, 2.0, 1e-14, 100).unwrap();
//! assert!((r.x - std::f64::consts::SQRT_2).abs() < 1e-14);
//! ```

use thiserror::Error;

/// A root found by [`brent`] or [`brent_near`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// The abscissa of the root.
    pub x: f64,
    /// The number of iterations (function evaluations after the bracket's two).
    pub iterations: usize,
}

/// Why a root was not found.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum RootError {
    /// `f(a)` and `f(b)` have the same sign (or no sign change was found within the limits).
    #[error("the root is not bracketed: f({a}) = {fa}, f({b}) = {fb}")]
    NotBracketed {
        /// One end of the interval.
        a: f64,
        /// The other end.
        b: f64,
        /// `f(a)`.
        fa: f64,
        /// `f(b)`.
        fb: f64,
    },
    /// The iteration limit was reached before the bracket shrank to the tolerance.
    #[error("no convergence after {iterations} iterations: x = {x}, f(x) = {residual}")]
    NotConverged {
        /// The best estimate.
        x: f64,
        /// `f(x)` there.
        residual: f64,
        /// The iterations done.
        iterations: usize,
    },
    /// The function returned NaN or an infinity.
    #[error("the function is not finite at x = {x}")]
    NonFinite {
        /// Where.
        x: f64,
    },
}

fn eval(f: &mut impl FnMut(f64) -> f64, x: f64) -> Result<f64, RootError> {
    let y = f(x);
    if y.is_finite() {
        Ok(y)
    } else {
        Err(RootError::NonFinite { x })
    }
}

/// A root of `f` in `[a, b]` to the absolute tolerance `tol` (see the module doc), in at most
/// `max_iter` iterations. `f(a)` and `f(b)` must differ in sign (a zero at either end is
/// returned at once).
pub fn brent(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    tol: f64,
    max_iter: usize,
) -> Result<Root, RootError> {
    let fa = eval(&mut f, a)?;
    let fb = eval(&mut f, b)?;
    brent_bracketed(&mut f, a, fa, b, fb, tol, max_iter)
}

/// Brent's iteration from a bracket whose end values are already known.
fn brent_bracketed(
    f: &mut impl FnMut(f64) -> f64,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
    tol: f64,
    max_iter: usize,
) -> Result<Root, RootError> {
    if fa == 0.0 {
        return Ok(Root {
            x: a,
            iterations: 0,
        });
    }
    if fb == 0.0 {
        return Ok(Root {
            x: b,
            iterations: 0,
        });
    }
    if (fa > 0.0) == (fb > 0.0) {
        return Err(RootError::NotBracketed { a, b, fa, fb });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for iteration in 1..=max_iter {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Ok(Root {
                x: b,
                iterations: iteration,
            });
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            // Inverse quadratic interpolation (secant when only two points are distinct).
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * xm * s, 1.0 - s)
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0)),
                    (qa - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = eval(f, b)?;
    }
    Err(RootError::NotConverged {
        x: b,
        residual: fb,
        iterations: max_iter,
    })
}

/// Most bracket doublings tried by [`brent_near`]: 2⁶⁰ times the first step covers any
/// interval of f64 values that a physical model uses.
const MAX_EXPANSIONS: usize = 60;

/// A root of `f` near the warm-start `guess`, within `[lo, hi]`: the bracket
/// `[guess − h, guess + h]` (clipped to `[lo, hi]`) grows from `h = step` by doubling until `f`
/// changes sign between the guess and one of its ends, then [`brent`] finishes. When the
/// guess is already close, this costs two or three evaluations more than the root itself.
///
/// ```
/// let r = arcc::numerics::brent_near(|x: f64| x.ln() - 1.0, 2.5, 0.1, 1e-3, 1e3, 1e-14, 100);
/// assert!((r.unwrap().x - std::f64::consts::E).abs() < 1e-13);
/// ```
pub fn brent_near(
    mut f: impl FnMut(f64) -> f64,
    guess: f64,
    step: f64,
    lo: f64,
    hi: f64,
    tol: f64,
    max_iter: usize,
) -> Result<Root, RootError> {
    let g = guess.clamp(lo, hi);
    let fg = eval(&mut f, g)?;
    if fg == 0.0 {
        return Ok(Root {
            x: g,
            iterations: 0,
        });
    }
    let mut h = if step.is_finite() && step != 0.0 {
        step.abs()
    } else {
        (hi - lo) * 1e-3
    };
    let (mut a, mut fa, mut b, mut fb) = (g, fg, g, fg);
    for _ in 0..MAX_EXPANSIONS {
        let a_new = (g - h).max(lo);
        if a_new < a {
            a = a_new;
            fa = eval(&mut f, a)?;
            if (fa > 0.0) != (fg > 0.0) {
                return brent_bracketed(&mut f, a, fa, g, fg, tol, max_iter);
            }
        }
        let b_new = (g + h).min(hi);
        if b_new > b {
            b = b_new;
            fb = eval(&mut f, b)?;
            if (fb > 0.0) != (fg > 0.0) {
                return brent_bracketed(&mut f, g, fg, b, fb, tol, max_iter);
            }
        }
        if a <= lo && b >= hi {
            break;
        }
        h *= 2.0;
    }
    Err(RootError::NotBracketed { a, b, fa, fb })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_to_machine_precision() {
        let r = brent(|x| (x - 1.0) * (x + 2.0) * (x - 3.5), 0.0, 2.0, 0.0, 100).unwrap();
        assert!((r.x - 1.0).abs() <= 4.0 * f64::EPSILON, "{r:?}");
    }

    #[test]
    fn typed_failures() {
        assert!(matches!(
            brent(|x| x * x + 1.0, -1.0, 1.0, 1e-12, 50),
            Err(RootError::NotBracketed { .. })
        ));
        assert!(matches!(
            brent(|x| x.ln(), -1.0, 2.0, 1e-12, 50),
            Err(RootError::NonFinite { x }) if x == -1.0
        ));
        assert!(matches!(
            brent(|x: f64| (x - 0.123_456_789).powi(3), 0.0, 1.0, 0.0, 3),
            Err(RootError::NotConverged { iterations: 3, .. })
        ));
        assert!(matches!(
            brent_near(|x| x * x + 1.0, 0.5, 0.1, -10.0, 10.0, 0.0, 50),
            Err(RootError::NotBracketed { a, b, .. }) if a == -10.0 && b == 10.0
        ));
    }

    #[test]
    fn warm_start_is_cheap() {
        let mut n = 0;
        let r = brent_near(
            |x: f64| {
                n += 1;
                x.exp() - 3.0
            },
            1.1,
            0.01,
            0.0,
            10.0,
            1e-15,
            100,
        )
        .unwrap();
        assert!((r.x - 3f64.ln()).abs() < 1e-14);
        assert!(n <= 12, "{n} evaluations");
    }
}
