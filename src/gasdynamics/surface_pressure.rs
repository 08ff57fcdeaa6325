//! The pressure on a plane surface that turns a uniform supersonic stream by θ: an attached
//! weak oblique shock for compression (θ > 0), a Prandtl–Meyer fan for expansion (θ < 0).
//! These are the exact inviscid values of shock-expansion theory for a sharp-edged panel.
//!
//! * The weak shock's wave angle in closed form, the trigonometric root of the θ–β–M cubic
//!   (Thompson, *Compressible-Fluid Dynamics*, 1972, §8.3; the same form as Wolf, AIAA J. 31,
//!   1993): with `a = 1 + (γ−1)M²/2`, `t = tan θ`,
//!   `λ = sqrt((M²−1)² − 3a(1 + (γ+1)M²/2) t²)`,
//!   `χ = [(M²−1)³ − 9a(a + (γ+1)M⁴/4) t²] / λ³`,
//!   `tan β = [M² − 1 + 2λ cos((4π + acos χ)/3)] / (3a t)`. No attached shock when λ² < 0
//!   or |χ| > 1 (beyond θ_max). At small θ the form loses digits to cancellation; one Newton
//!   step on θ–β–M ([`theta_from_beta`]) restores them. Checked against the bracketed root
//!   of [`super::oblique_shock()`] in the tests below.
//! * The jump: `p2/p1 = 1 + 2γ/(γ+1)(M² sin²β − 1)` (NACA 1135 eq. 93).
//! * Expansion: `ν(M2) = ν(M1) + |θ|` ([`super::prandtl_meyer`], inverted by a safeguarded
//!   Newton iteration here) and the isentropic
//!   `p2/p1 = (p0/p)(M1) / (p0/p)(M2)`; past ν_max the flow has expanded to vacuum, p2 = 0.
//! * Below |θ| = [`SMALL_TURN_RAD`], where the closed form loses digits to cancellation,
//!   Busemann's second-order expansion, the same for both signs (Anderson, *Modern
//!   Compressible Flow*, 3rd ed., eq. 9.58 and §9.8): `Cp = C1 θ + C2 θ²`,
//!   `C1 = 2/sqrt(M²−1)`, `C2 = ((γ+1)M⁴ − 4(M²−1)) / (2(M²−1)²)`; the two meet there to
//!   about 1e-7 of Cp (1e-11 absolute) at M 1.5, less at higher Mach.

use super::isentropic::p0_p;
use super::oblique_shock::theta_from_beta;
use super::prandtl_meyer::{mach_from_prandtl_meyer, prandtl_meyer_max_rad, prandtl_meyer_rad};
use std::f64::consts::PI;

/// Turning angle below which Busemann's second-order form replaces the exact relations (rad).
pub const SMALL_TURN_RAD: f64 = 1e-4;

/// The weak oblique shock's wave angle β (rad) for a deflection `0 < theta_rad` at `mach1 > 1`
/// in closed form; `None` when the shock is detached (θ > θ_max).
pub fn weak_shock_beta_rad(mach1: f64, theta_rad: f64, gamma: f64) -> Option<f64> {
    let m2 = mach1 * mach1;
    let a = 1.0 + 0.5 * (gamma - 1.0) * m2;
    let t = theta_rad.tan();
    let b = m2 - 1.0;
    let lam2 = b * b - 3.0 * a * (1.0 + 0.5 * (gamma + 1.0) * m2) * t * t;
    if lam2 < 0.0 {
        return None;
    }
    let lam = lam2.sqrt();
    let chi = (b * b * b - 9.0 * a * (a + 0.25 * (gamma + 1.0) * m2 * m2) * t * t) / (lam2 * lam);
    if !(-1.0..=1.0).contains(&chi) {
        return None;
    }
    let tan_beta = (b + 2.0 * lam * ((4.0 * PI + chi.acos()) / 3.0).cos()) / (3.0 * a * t);
    let beta0 = tan_beta.atan();
    // One Newton step on θ(β) = θ: at small θ the closed form loses up to 1e-4 of β − μ to
    // cancellation (M 4, θ 1e-4); the step restores it to rounding. Skipped near detachment,
    // where dθ/dβ → 0 and the closed form is accurate by itself.
    let f = |beta: f64| theta_from_beta(mach1, beta, gamma) - theta_rad;
    let h = NEWTON_STEP_RAD;
    let slope = (f(beta0 + h) - f(beta0 - h)) / (2.0 * h);
    if slope > MIN_NEWTON_SLOPE {
        let beta1 = beta0 - f(beta0) / slope;
        if (beta1 - beta0).abs() < 1e-4 {
            return Some(beta1);
        }
    }
    Some(beta0)
}

/// The difference step of the Newton polish's slope dθ/dβ (rad): its truncation error
/// (≈ h² θ'''/6) is far below what the one step needs.
const NEWTON_STEP_RAD: f64 = 1e-6;
/// Below this slope dθ/dβ (near detachment) the Newton polish is skipped.
const MIN_NEWTON_SLOPE: f64 = 0.1;

/// Busemann's second-order pressure coefficient of a turn `theta_rad` (either sign) at
/// `mach1 > 1`.
#[inline]
pub fn busemann_cp(mach1: f64, theta_rad: f64, gamma: f64) -> f64 {
    let b2 = mach1 * mach1 - 1.0;
    let m4 = mach1.powi(4);
    let c1 = 2.0 / b2.sqrt();
    let c2 = ((gamma + 1.0) * m4 - 4.0 * b2) / (2.0 * b2 * b2);
    theta_rad * (c1 + c2 * theta_rad)
}

/// p2/p1 behind the attached weak shock of a compression `theta_rad > 0`, or `None` when
/// detached.
pub fn compression_p2_p1(mach1: f64, theta_rad: f64, gamma: f64) -> Option<f64> {
    let beta = weak_shock_beta_rad(mach1, theta_rad, gamma)?;
    let mn = mach1 * beta.sin();
    Some(1.0 + 2.0 * gamma / (gamma + 1.0) * (mn * mn - 1.0).max(0.0))
}

/// p2/p1 after a Prandtl–Meyer expansion by `turn_rad ≥ 0` from `mach1 ≥ 1` (0 past ν_max).
pub fn expansion_p2_p1(mach1: f64, turn_rad: f64, gamma: f64) -> f64 {
    let nu1 = prandtl_meyer_rad(mach1, gamma);
    let nu2 = nu1 + turn_rad.max(0.0);
    if nu2 >= prandtl_meyer_max_rad(gamma) {
        return 0.0;
    }
    let m2 = mach_after_turn(mach1, nu1, nu2, gamma);
    p0_p(mach1, gamma) / p0_p(m2, gamma)
}

/// Newton iterations allowed in [`mach_after_turn`]: it converges in 4–7; the limit only
/// stops a pathological case, which then keeps the bisection-safeguarded iterate.
const PM_MAX_ITERATIONS: usize = 60;

/// The Mach number (> `mach1`) whose Prandtl–Meyer angle is `nu2_rad` (ν(M1) ≤ ν2 < ν_max):
/// Newton's method on ν in `s = sqrt(M² − 1)`, where `dν/ds = s²(1 − 1/r)/((1 + s²/r)(1 + s²))`
/// with `r = (γ+1)/(γ−1)`, safeguarded by bisection on the bracket `[s1, s_hi]`; `s_hi`
/// starts from the large-M expansion `ν ≈ ν_max − (r − 1)/s` (which ν exceeds) and doubles
/// until it brackets. The first iterate is the tangent's from `s1` with ν(M1) = `nu1_rad`
/// given, s1 + (ν2 − ν1)/ν'(s1), which the panels' small turns need one or two steps from
/// (the bracket's midpoint took four to seven). The same root as
/// [`mach_from_prandtl_meyer`] (Brent) to 1e-12 (test below), in fewer evaluations of ν.
fn mach_after_turn(mach1: f64, nu1_rad: f64, nu2_rad: f64, gamma: f64) -> f64 {
    let r = (gamma + 1.0) / (gamma - 1.0);
    let rs = r.sqrt();
    let nu = |s: f64| rs * (s / rs).atan() - s.atan();
    let mut lo = (mach1 * mach1 - 1.0).max(0.0).sqrt();
    let mut hi = ((r - 1.0) / (prandtl_meyer_max_rad(gamma) - nu2_rad)).max(2.0 * lo + 1.0);
    while nu(hi) < nu2_rad {
        if hi > 1e12 {
            return mach_from_prandtl_meyer(nu2_rad, gamma).unwrap_or(f64::INFINITY);
        }
        hi *= 2.0;
    }
    let slope = |s: f64| {
        let s2 = s * s;
        s2 * (1.0 - 1.0 / r) / ((1.0 + s2 / r) * (1.0 + s2))
    };
    let tangent = lo + (nu2_rad - nu1_rad) / slope(lo);
    let mut s = if tangent > lo && tangent < hi {
        tangent
    } else {
        0.5 * (lo + hi)
    };
    for _ in 0..PM_MAX_ITERATIONS {
        let f = nu(s) - nu2_rad;
        if f < 0.0 {
            lo = s;
        } else {
            hi = s;
        }
        let mut next = s - f / slope(s);
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        let done = (next - s).abs() <= 1e-15 * s;
        s = next;
        if done || hi - lo <= 1e-15 * hi {
            break;
        }
    }
    (1.0 + s * s).sqrt()
}

/// The pressure coefficient `(p2/p1 − 1)/(γM²/2)` of a turn `theta_rad` at `mach1 > 1` by
/// shock-expansion theory; `None` for a compression beyond detachment.
pub fn shock_expansion_cp(mach1: f64, theta_rad: f64, gamma: f64) -> Option<f64> {
    let q = 0.5 * gamma * mach1 * mach1;
    if theta_rad.abs() < SMALL_TURN_RAD {
        Some(busemann_cp(mach1, theta_rad, gamma))
    } else if theta_rad > 0.0 {
        compression_p2_p1(mach1, theta_rad, gamma).map(|r| (r - 1.0) / q)
    } else {
        Some((expansion_p2_p1(mach1, -theta_rad, gamma) - 1.0) / q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gasdynamics::oblique_shock::{oblique_shock, theta_max, ShockBranch};

    #[test]
    fn closed_form_matches_the_bracketed_root() {
        // Against Brent's root of θ–β–M (oblique_shock.rs): 1e-9 rad, well above both
        // methods' rounding except within 1e-3 of θ_max, where β is ill-conditioned; from
        // θ = 1e-4 (the small-turn switch), where the unpolished form was 3e-8 off, up.
        for &m in &[1.5, 2.0, 4.0, 8.0, 20.0] {
            let (t_max, _) = theta_max(m, 1.4);
            let small = [1e-4, 3e-4, 1e-3, 3e-3];
            let grid = (1..100).map(|i| t_max * f64::from(i) / 100.0 * (1.0 - 1e-3));
            for t in small.into_iter().chain(grid) {
                let exact = oblique_shock(m, t, 1.4, ShockBranch::Weak).unwrap();
                let b = weak_shock_beta_rad(m, t, 1.4).unwrap();
                assert!(
                    (b - exact.beta_rad).abs() < 1e-9,
                    "M {m} θ {t}: {b} {}",
                    exact.beta_rad
                );
            }
            assert!(weak_shock_beta_rad(m, t_max * 1.001, 1.4).is_none());
        }
    }

    #[test]
    fn newton_expansion_matches_brent() {
        // The same root as mach_from_prandtl_meyer (Brent) to 1e-12 relative (both converge
        // to rounding; dν/dM → 0 at high M magnifies an ulp of ν there).
        for &m1 in &[1.2, 2.0, 4.0, 10.0, 25.0] {
            for &turn in &[1e-4, 0.01, 0.1, 0.5, 1.0] {
                let nu2 = prandtl_meyer_rad(m1, 1.4) + turn;
                if nu2 >= prandtl_meyer_max_rad(1.4) {
                    continue;
                }
                let a = mach_after_turn(m1, prandtl_meyer_rad(m1, 1.4), nu2, 1.4);
                let b = mach_from_prandtl_meyer(nu2, 1.4).unwrap();
                assert!((a / b - 1.0).abs() < 1e-12, "M1 {m1} turn {turn}: {a} {b}");
            }
        }
    }

    #[test]
    fn continuous_through_the_small_turn_switch() {
        // Busemann against the exact relations at the switch: 1e-6 of Cp (≈ 1e-4 there);
        // Busemann's O(θ³) term is about 1e-7 of Cp at M 1.5 and 20.
        for &m in &[1.5, 4.0, 20.0] {
            for s in [1.0, -1.0] {
                let t = s * SMALL_TURN_RAD;
                let q = 0.5 * 1.4 * m * m;
                let exact = if s > 0.0 {
                    (compression_p2_p1(m, t, 1.4).unwrap() - 1.0) / q
                } else {
                    (expansion_p2_p1(m, -t, 1.4) - 1.0) / q
                };
                let approx = busemann_cp(m, t, 1.4);
                assert!(
                    (exact - approx).abs() < 1e-6 * exact.abs(),
                    "M {m} θ {t}: {}",
                    (exact - approx) / exact
                );
            }
        }
    }
}
