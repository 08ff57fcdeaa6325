//! The limits a closure runs into: the most duct fuel the burner passes without choking (the
//! scram's fuel limit, and the ejector's in Fabri's supersonic regime), and the Fabri limit of
//! the air beside the plume ([`super::cycle`]).

use super::control_volume::ExitWarm;
use super::cycle::{choke_margin, is_choke, MAX_ITER, REL_TOL};
use super::duct::{fabri_fill, solve, Branches, DuctInputs, DuctSolution};
use super::gas::Branch;
use super::warm_start::{near_root, Hint, Tried};
use super::ArccError;

/// A duct-fuel scale at the burner's choking limit and the choking margin's slope there (per
/// unit of scale), for the next limit's Newton start.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FuelLimit {
    /// The scale.
    pub scale: f64,
    /// The margin's slope, when two tried points were near enough the root to give it.
    pub slope: Option<f64>,
    /// The limit of the call before, when that one was at its limit too: with `scale`, the
    /// linear extrapolation the next search starts from ([`Hint::from_history`]).
    pub before: Option<f64>,
}

/// The largest duct-fuel scale in [0, 1] at which `run` does not choke the burner, and its
/// solution, given a choke at scale 1; `zero` is the solution at scale 0 if already solved.
/// `None` if the burner chokes even at scale 0, or, with `near_only`, if no limit is found
/// near `last` (the limit may have left [0, 1]: the caller checks the ends). The burner's
/// choking margin is continuous in the fuel scale (negative beyond the limit), so Brent
/// converges on it in about ten solutions where bisection to the same 1e-9 took thirty;
/// from the previous limit (`last`, a step of the same flight before), Newton's step with
/// its slope takes two to four (near the scram's edge, with hardly any duct fuel, the limit
/// moves by half its value in a 0.001 change of Mach).
pub(super) fn most_fuel_unchoked(
    mut run: impl FnMut(f64) -> Result<DuctSolution, ArccError>,
    zero: Option<DuctSolution>,
    last: Option<FuelLimit>,
    near_only: bool,
) -> Result<Option<(FuelLimit, DuctSolution)>, ArccError> {
    let mut tried = Tried::default();
    let mut residual = |scale: f64| {
        let duct = run(scale);
        tried.record(scale, choke_margin(&duct), duct.ok())
    };
    let tol = 1e-9;
    let hint = last.map(|l| match l.before {
        // Extrapolated, where the limit moves smoothly (by under 1 % a call).
        Some(_) => Hint::from_history(l.scale, l.before, l.slope),
        None => Hint {
            guess: l.scale,
            step: 0.1 * l.scale.max(1e-3),
            slope: l.slope,
        },
    });
    let root = match near_root(&mut residual, hint, 0.0, 1.0, tol) {
        Some(x) => x,
        None if near_only => return Ok(None),
        None => {
            let r0 = zero.map_or_else(|| residual(0.0), |d0| d0.margin);
            if r0.is_nan() || r0 < 0.0 {
                return Ok(None);
            }
            match crate::numerics::brent(&mut residual, 0.0, 1.0, tol, MAX_ITER) {
                Ok(r) => r.x,
                Err(_) => 0.0,
            }
        }
    };
    // The unchoked side of the root.
    // A root taken at its first point gives no new slope: the previous limit's still holds.
    let slope = tried
        .slope_at(root, 10.0 * tol)
        .or(last.and_then(|l| l.slope));
    let before = last.map(|l| l.scale);
    let limit = |scale| FuelLimit {
        scale,
        slope,
        before,
    };
    if let Some(d) = tried.solution_at(root) {
        return Ok(Some((limit(root), d)));
    }
    if let Some(d0) = zero.filter(|_| root == 0.0) {
        return Ok(Some((limit(0.0), d0)));
    }
    for k in 0..40 {
        let trial = (root * (1.0 - 1e-9 * f64::from(k * k))).max(0.0);
        match run(trial) {
            Ok(dm) => return Ok(Some((limit(trial), dm))),
            Err(e) if is_choke(&e) => {}
            Err(e) => return Err(e),
        }
    }
    Ok(zero.map(|d0| (limit(0.0), d0)))
}

/// The duct with its air choked beside the plume (or the struts) at `air`, in Fabri's
/// supersonic regime: the mixed flow stays supersonic and the back pressure no longer reaches
/// upstream (a subsonic exit above p∞ cannot leave the duct); the duct fuel cut back to what
/// the supersonic burner passes, as in scram. `subsonic` where even no duct fuel chokes it.
pub(super) fn fabri_regime(
    d: &DuctInputs,
    air: f64,
    p0: f64,
    warm: &mut ExitWarm,
    subsonic: DuctSolution,
) -> Result<DuctSolution, ArccError> {
    let fabri = Branches {
        air: Branch::Subsonic,
        mixed: Branch::Supersonic,
    };
    let last = warm.fuel_limit;
    let mut run = |scale: f64| solve(d, air, p0, fabri, scale, warm);
    let duct = match run(1.0) {
        Ok(sup) => sup,
        Err(e) if is_choke(&e) => match most_fuel_unchoked(&mut run, None, last, false)? {
            Some((limit, sup)) => {
                warm.fuel_limit = Some(limit);
                sup
            }
            None => subsonic,
        },
        Err(_) => subsonic,
    };
    Ok(duct)
}

/// The Fabri limit near `guess`: the largest air flow below `upper` whose fill
/// ([`fabri_fill`]) is still negative, by a root of the fill alone (no duct solved).
pub(super) fn fabri_limit_near(d: &DuctInputs, p0: f64, guess: f64, upper: f64) -> Option<f64> {
    let fill = |air: f64| fabri_fill(d, air, p0);
    if guess <= 0.0 || guess >= upper {
        return None;
    }
    let tol = REL_TOL * upper;
    let r = crate::numerics::brent_near(
        fill,
        guess,
        1e-4 * guess,
        1e-4 * upper,
        upper,
        tol,
        MAX_ITER,
    )
    .ok()?;
    let mut air = r.x;
    for _ in 0..40 {
        if fill(air) < 0.0 {
            return Some(air);
        }
        air *= 1.0 - 1e-9;
    }
    None
}
