//! Closing the cycle: one unknown and one condition per phase (ENGINE-DESIGN.md §3), each a
//! bracketed Brent root ([`crate::numerics::brent`]). A phase exists when its root exists.
//!
//! | phase | unknown | condition |
//! |---|---|---|
//! | scram | none (air = the started capture, supersonic 1 → 5) | the burner does not choke; if it would, the duct fuel is cut back until it does not (dual-mode limit) |
//! | ram | the duct-fuel scale behind the normal shock of the started capture (the constant-area isolator's only subsonic state) | thermal choking at the burner exit, M5 = 1; where even the full duct fuel leaves the burner unchoked, the normal shock (a fallback behind scram); where it chokes with none, the inlet unstarts (the ejector's closure) |
//! | ejector (and the ram with its inlet unstarted, where the ramp shock is attached) | the entrained air flow, up to the Fabri limit, the struts' choking and the capture | the burned flow leaves the duct: p5 = p∞ with M5 < 1, or M5 = 1; at the Fabri limit, Fabri's supersonic regime (`limits.rs`) |
//! | rocket | none | no air: q∞ below `airbreathing_q_min_pa`, or no other phase closes |
//!
//! The phases are tried fastest first. A started inlet stays started: when the previous call
//! was ram or scram, that phase is tried first of all and kept while it closes (the inlet's
//! start/unstart hysteresis, Heiser & Pratt 1994, §6.2), so the engine does not chatter
//! between ram and scram on consecutive steps; it leaves ram or scram only when that phase's
//! solution stops existing.

use super::control_volume::ExitWarm;
use super::duct::{air_passage_chokes, solve, DuctInputs, DuctSolution};
use super::gas::Branch;
use super::inlet::InletState;
pub use super::limits::FuelLimit;
use super::limits::{fabri_limit_near, fabri_regime, most_fuel_unchoked};
pub use super::warm_start::Hint;
use super::warm_start::{near_root, Tried};
use super::{ArccError, EjectorConstraint};
use crate::engine::OperatingPhase;

/// Brent tolerance on the air flow, relative to its bracket (1e-10: far below the 1e-6 at
/// which thrust changes are visible, and a few iterations more than 1e-6).
pub(super) const REL_TOL: f64 = 1e-10;
/// Iteration cap of the closures' root-finds (Brent needs about 10–40 here).
pub(super) const MAX_ITER: usize = 100;

/// A closed cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closed {
    /// The phase that closed.
    pub phase: OperatingPhase,
    /// The duct's stations.
    pub duct: DuctSolution,
    /// Which constraint set the air flow.
    pub constraint: EjectorConstraint,
    /// The closure's unknown at the solution (the duct-fuel scale of scram, the air's total
    /// pressure of ram, the air flow of the ejector), for the next call to start from.
    pub unknown: f64,
    /// The closure residual's slope at the root (per unit of the unknown), from the two tried
    /// points nearest it, for the next call's Newton step; `None` where nothing was solved for.
    pub slope: Option<f64>,
}

/// Weight of the burner's choking margin against the exit's pressure excess p5/p∞ − 1 in the
/// ejector's residual: margins are a few per cent where pressure excesses are of order one.
const MARGIN_WEIGHT: f64 = 100.0;

/// A closure's root where the burner's choking margin (or the ejector's exit pressure excess)
/// is above this is a jump of the residual to a choked air passage, not the condition sought.
/// A true root's margin is below the root tolerance times the residual's slope, 1e-9 or less.
const JUMP_MARGIN: f64 = 1e-6;

pub(super) fn is_choke(e: &ArccError) -> bool {
    matches!(e, ArccError::Choked { .. } | ArccError::ThermalChoke { .. })
}

/// The burner's choking margin of a duct solution, continuous through the limit: the exit's
/// margin, the (negative) margin of a thermal choke, −1 for an air passage that chokes first,
/// NaN for a solution that failed otherwise.
pub(super) fn choke_margin(duct: &Result<DuctSolution, ArccError>) -> f64 {
    match duct {
        Ok(duct) => duct.margin,
        Err(ArccError::ThermalChoke { margin }) => *margin,
        Err(e) if is_choke(e) => -1.0,
        Err(_) => f64::NAN,
    }
}

/// Scram: the started capture, supersonic throughout.
///
/// `was_scram` (the previous call closed in scram) orders the two end solutions: the full
/// duct fuel first when the engine is already in scram, where it usually closes at once; the
/// duct without its fuel first otherwise, where it usually chokes (an ejector in supersonic
/// flight) and scram is ruled out in one duct solution. The result does not depend on it.
pub fn scram(
    d: &DuctInputs,
    inlet: &InletState,
    warm: &mut ExitWarm,
    was_scram: bool,
) -> Result<Option<Closed>, ArccError> {
    let Some(s) = inlet.started else {
        return Ok(None);
    };
    if s.flow.mach() <= 1.0 {
        return Ok(None);
    }
    let air = s.flow.mass_flow_kg_s;
    let run =
        |scale: f64, warm: &mut ExitWarm| solve(d, air, s.p0_pa, Branch::Supersonic, scale, warm);
    let closed = |duct, constraint, unknown| {
        Some(Closed {
            phase: OperatingPhase::Scram,
            duct,
            constraint,
            unknown,
            slope: None,
        })
    };
    // Still at the fuel limit of the previous call: Newton from it, before the ends.
    if let Some(last) = warm.fuel_limit.filter(|_| was_scram) {
        if let Some((limit, duct)) = most_fuel_unchoked(|x| run(x, warm), None, Some(last), true)? {
            warm.fuel_limit = Some(limit);
            return Ok(closed(duct, EjectorConstraint::FuelLimited, limit.scale));
        }
    }
    let mut zero = None;
    if !was_scram {
        match run(0.0, warm) {
            Ok(d0) => zero = Some(d0),
            Err(e) if is_choke(&e) => return Ok(None),
            Err(e) => return Err(e),
        }
    }
    let full_fuel = match zero.filter(|_| d.duct_fuel_kg_s(air, 1.0) <= 0.0) {
        // No duct fuel asked beyond the rockets' hydrogen: the full duct is the one solved.
        Some(d0) => Some(d0),
        None => match run(1.0, warm) {
            Ok(duct) => Some(duct),
            Err(e) if is_choke(&e) => None,
            Err(e) => return Err(e),
        },
    };
    if let Some(duct) = full_fuel {
        warm.fuel_limit = None;
        return Ok(closed(duct, EjectorConstraint::Capture, 1.0));
    }
    // Dual-mode limit: the most duct fuel that does not choke the burner (the search from the
    // previous limit, if there was one, has failed above).
    let Some((limit, duct)) = most_fuel_unchoked(|x| run(x, warm), zero, None, false)? else {
        return Ok(None);
    };
    warm.fuel_limit = Some(limit);
    Ok(closed(duct, EjectorConstraint::FuelLimited, limit.scale))
}

/// Ram: the started capture behind a normal shock, subsonic burning, thermally choked at
/// station 5 with the duct fuel cut back to what the burner passes.
///
/// The isolator is the duct's constant area ahead of the struts. A shock train there that
/// leaves the air subsonic across the whole area conserves mass, momentum and energy, so it
/// ends in the normal-shock state of the started capture whatever its length (Heiser & Pratt
/// 1994, §6.2: a weaker pressure rise leaves a supersonic core, the dual mode, which this 1-D
/// duct does not model). The unknown is therefore the duct fuel: the burner chokes exactly at
/// station 5 (`ThermalChoke`). Where it chokes with no duct fuel at all (the rockets' excess
/// hydrogen is more than it passes), the shock is expelled and the inlet unstarts: ram does not
/// close and the ejector's closure (pitot recovery, spillage) takes over. Where even the full
/// duct fuel leaves it unchoked, the normal-shock ramjet with a subsonic exit is the fallback
/// behind scram (`NormalShock`).
///
/// Until 2026-12-15 the unknown was the air's total pressure between the normal-shock and the
/// ramp-shock value: up to twice the normal shock's, a subsonic state whose stream thrust
/// exceeded the incoming flow's by up to 2 MN with no wall to push it.
pub fn ram(
    d: &DuctInputs,
    inlet: &InletState,
    warm: &mut ExitWarm,
    hint: Option<Hint>,
) -> Result<Option<Closed>, ArccError> {
    let Some(s) = inlet.started else {
        return Ok(None);
    };
    let air = s.flow.mass_flow_kg_s;
    // The normal shock of the started capture (the duct recovers its total pressure at
    // station 1 to the root tolerance of its area solve).
    let p0_ns = if s.flow.mach() > 1.0 {
        s.normal_shock(d.params.duct_area_m2())?.stagnation()?.1
    } else {
        s.p0_pa
    };
    let run = |scale: f64, warm: &mut ExitWarm| solve(d, air, p0_ns, Branch::Subsonic, scale, warm);
    let closed = |duct, constraint, unknown, slope| {
        Some(Closed {
            phase: OperatingPhase::Ram,
            duct,
            constraint,
            unknown,
            slope,
        })
    };
    let mut tried = Tried::default();
    let mut residual = |scale: f64| {
        let duct = run(scale, warm);
        tried.record(scale, choke_margin(&duct), duct.ok())
    };
    let tol = 1e-9;
    let x = match near_root(&mut residual, hint, 0.0, 1.0, tol) {
        Some(x) => x,
        None => {
            // The margin falls as duct fuel is added (more heat and more mass into the
            // constant-area burner, up to the asked equivalence ratio of at most 1), so a
            // burner that chokes without duct fuel rules the started ram out in one solution,
            // the common case (the rockets' own hydrogen chokes it: the inlet unstarts).
            let fuel_asked = d.duct_fuel_kg_s(air, 1.0) > 0.0;
            if fuel_asked {
                let r_none = residual(0.0);
                if r_none.is_nan() || r_none < 0.0 {
                    return Ok(None); // the inlet unstarts
                }
            }
            let r_full = residual(1.0);
            if r_full.is_nan() {
                return Ok(None);
            }
            if r_full >= 0.0 {
                // Even the full duct fuel leaves the burner unchoked behind the normal shock.
                let duct = tried.solution_at(1.0).map_or_else(|| run(1.0, warm), Ok)?;
                return Ok(closed(duct, EjectorConstraint::NormalShock, 1.0, None));
            }
            if !fuel_asked {
                // No duct fuel to cut back (the rockets' exhaust brings more hydrogen than the
                // asked equivalence ratio needs): the burner chokes on it.
                return Ok(None); // the inlet unstarts
            }
            crate::numerics::brent(&mut residual, 0.0, 1.0, tol, MAX_ITER)?.x
        }
    };
    // The root may sit on the choked side by a rounding: step to the nearest unchoked point.
    let slope = tried.slope_at(x, 10.0 * tol);
    let mut scale = x;
    let mut duct = tried.solution_at(x).map_or_else(|| run(x, warm), Ok);
    for k in 1..=40 {
        if duct.is_ok() {
            break;
        }
        scale = (x - 1e-9 * f64::from(k * k)).max(0.0);
        duct = run(scale, warm);
    }
    let duct = duct?;
    if duct.margin > JUMP_MARGIN {
        // The root is a jump of the residual to a choked air passage, not the thermal choke.
        return Ok(None);
    }
    Ok(closed(duct, EjectorConstraint::ThermalChoke, scale, slope))
}

/// The ejector's residual for a duct solution: positive while the burned flow leaves against
/// p∞ unchoked; zero where its pressure falls to p∞ or where the burner reaches its choking
/// limit, whichever comes first. The choking margin is continuous through the limit (negative
/// beyond it), so the residual is too, and Brent converges superlinearly on either condition
/// instead of bisecting a jump.
fn ejector_residual(duct: &Result<DuctSolution, ArccError>, p_inf_pa: f64) -> f64 {
    match duct {
        Ok(duct) if duct.burned_5.mach() < 1.0 => {
            (duct.burned_5.p_pa / p_inf_pa - 1.0).min(MARGIN_WEIGHT * duct.margin)
        }
        Ok(_) => -1.0,
        Err(ArccError::ThermalChoke { margin }) => MARGIN_WEIGHT * margin,
        Err(e) if is_choke(e) => -1.0,
        Err(_) => f64::NAN,
    }
}

/// Ejector: the entrained air flow that lets the burned flow leave the duct.
pub fn ejector(
    d: &DuctInputs,
    inlet: &InletState,
    p_inf_pa: f64,
    warm: &mut ExitWarm,
    hint: Option<Hint>,
) -> Result<Option<Closed>, ArccError> {
    let p0 = inlet.p0_unstarted_pa;
    // Upper bound of the air flow: what the duct can pass beside the struts at all (sonic
    // air in the whole passage), and what the lip can see.
    let passage = d.params.strut_passage_area_m2();
    let sonic = super::gas::Flow::at_rest(d.air_at_1.gas, d.air_t0_k, p0, 1.0).sonic()?;
    let choke_kg_s = passage / sonic.area_m2();
    let (mut upper, mut cap) = (choke_kg_s, EjectorConstraint::StrutChoke);
    let started_capture = inlet.started.map(|s| s.flow.mass_flow_kg_s);
    let capture = started_capture.unwrap_or(inlet.capture_max_kg_s);
    if capture < upper {
        (upper, cap) = (capture, EjectorConstraint::Capture);
    }
    let closed = |duct, constraint, unknown, slope| {
        Some(Closed {
            phase: OperatingPhase::Ejector,
            duct,
            constraint,
            unknown,
            slope,
        })
    };
    // Still at the Fabri limit of the previous call: the limit from the fill, and one duct
    // solution there. The burned flow still leaving unchoked against p∞ there means no root
    // below it (the result the search below would reach by bisecting the residual's jump).
    if let Some(g) = warm.fabri_air_kg_s.take() {
        if let Some(air) = fabri_limit_near(d, p0, g, upper) {
            let duct = solve(d, air, p0, Branch::Subsonic, 1.0, warm);
            if ejector_residual(&duct, p_inf_pa) > 0.0 {
                let duct = fabri_regime(d, air, p0, warm, duct?)?;
                warm.fabri_air_kg_s = Some(air);
                return Ok(closed(duct, EjectorConstraint::FabriLimit, air, None));
            }
        }
    }
    let mut tried = Tried::default();
    let mut residual = |air: f64| {
        let duct = solve(d, air, p0, Branch::Subsonic, 1.0, warm);
        let r = ejector_residual(&duct, p_inf_pa);
        tried.record(air, r, duct.ok())
    };
    let lo = upper * 1e-4;
    let tol = REL_TOL * upper;
    let x = match near_root(&mut residual, hint, lo, upper, tol) {
        Some(x) => x,
        None => {
            let (r_lo, r_hi) = (residual(lo), residual(upper * (1.0 - 1e-9)));
            if r_lo.is_nan() || r_lo <= 0.0 {
                return Ok(None); // not even a trickle of air leaves against p∞
            }
            if r_hi >= 0.0 {
                if cap == EjectorConstraint::Capture && started_capture.is_some() {
                    return Ok(None); // the duct swallows the whole started capture: ram or scram
                }
                let air = upper * (1.0 - 1e-9);
                let mut duct = solve(d, air, p0, Branch::Subsonic, 1.0, warm)?;
                if cap == EjectorConstraint::StrutChoke {
                    duct = fabri_regime(d, air, p0, warm, duct)?;
                }
                return Ok(closed(duct, cap, air, None));
            }
            crate::numerics::brent(&mut residual, lo, upper, tol, MAX_ITER)?.x
        }
    };
    // The side of the root where the duct still has a solution.
    let slope = tried.slope_at(x, 10.0 * tol);
    let mut air = x;
    let mut duct = tried
        .solution_at(x)
        .map_or_else(|| solve(d, air, p0, Branch::Subsonic, 1.0, warm), Ok);
    for _ in 0..40 {
        if duct.is_ok() {
            break;
        }
        air *= 1.0 - 1e-9;
        duct = solve(d, air, p0, Branch::Subsonic, 1.0, warm);
    }
    let duct = duct?;
    // At the root the burner is at its choking limit (the exit is sonic in equilibrium), or
    // the exit pressure matches p∞, or neither: the root is a jump of the residual where the
    // air chokes beside the plume (the Fabri limit) or beside the struts with the exit still
    // above p∞ and unchoked.
    if duct.margin < JUMP_MARGIN {
        return Ok(closed(duct, EjectorConstraint::ExitChoked, air, slope));
    }
    if (duct.burned_5.p_pa / p_inf_pa - 1.0).abs() < JUMP_MARGIN {
        return Ok(closed(duct, EjectorConstraint::PressureMatch, air, slope));
    }
    let strut = air_passage_chokes(d, air * (1.0 + 1e-8), p0);
    let duct = fabri_regime(d, air, p0, warm, duct)?;
    if strut {
        Ok(closed(duct, EjectorConstraint::StrutChoke, air, None))
    } else {
        warm.fabri_air_kg_s = Some(air);
        Ok(closed(duct, EjectorConstraint::FabriLimit, air, None))
    }
}
