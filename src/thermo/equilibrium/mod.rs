//! Chemical equilibrium of ideal-gas mixtures by Gibbs-energy minimisation, with the
//! element-potential method of Gordon & McBride (NASA RP-1311, 1994), at fixed (T,p), (h,p)
//! or (s,p); and frozen states of a fixed composition.

mod frozen;
mod newton;
mod state;

pub use frozen::{frozen_hp, frozen_sp, frozen_tp};
pub use state::EquilibriumState;

use super::data::SPECIES;
use super::error::{finite, positive, ThermoError};
use super::mixture::ElementBudget;
use newton::{iterate, Active, Constraint, Iterate};

/// Temperature of the cold start of (h,p) and (s,p) problems, K (RP-1311 section 3.4).
pub const COLD_START_T_K: f64 = 3800.0;

/// Equilibrium at fixed temperature and pressure. `warm` is a previous solution to start
/// from (used when it has the same elements present); `None` starts cold.
pub fn equilibrium_tp(
    elements: &ElementBudget,
    temperature_k: f64,
    pressure_pa: f64,
    warm: Option<&EquilibriumState>,
) -> Result<EquilibriumState, ThermoError> {
    let t = positive("temperature_k", temperature_k)?;
    solve(elements, pressure_pa, Constraint::Tp(t), warm)
}

/// Equilibrium at fixed specific enthalpy (J/kg, with enthalpies of formation) and pressure.
pub fn equilibrium_hp(
    elements: &ElementBudget,
    enthalpy_j_kg: f64,
    pressure_pa: f64,
    warm: Option<&EquilibriumState>,
) -> Result<EquilibriumState, ThermoError> {
    let h = finite("enthalpy_j_kg", enthalpy_j_kg)?;
    solve(elements, pressure_pa, Constraint::Hp(h), warm)
}

/// Equilibrium at fixed specific entropy (J/(kg K)) and pressure.
pub fn equilibrium_sp(
    elements: &ElementBudget,
    entropy_j_kg_k: f64,
    pressure_pa: f64,
    warm: Option<&EquilibriumState>,
) -> Result<EquilibriumState, ThermoError> {
    let s = finite("entropy_j_kg_k", entropy_j_kg_k)?;
    solve(elements, pressure_pa, Constraint::Sp(s), warm)
}

fn solve(
    elements: &ElementBudget,
    pressure_pa: f64,
    constraint: Constraint,
    warm: Option<&EquilibriumState>,
) -> Result<EquilibriumState, ThermoError> {
    let p = positive("pressure_pa", pressure_pa)?;
    elements.check()?;
    let b0 = &elements.mol_per_kg;
    let active = Active::of(b0);
    let t_fixed = match constraint {
        Constraint::Tp(t) => {
            check_range(&active, t)?;
            t
        }
        _ => COLD_START_T_K,
    };
    let mut it = match warm {
        Some(w) if w.active == active && w.is_equilibrium => w.start,
        _ => Iterate::cold(b0, &active, t_fixed),
    };
    let iterations = match iterate(b0, p, constraint, &active, &mut it) {
        Ok(n) => n,
        // A warm start far from the answer may fail where a cold one succeeds.
        Err(e) if warm.is_some() && e.is_convergence_failure() => {
            it = Iterate::cold(b0, &active, t_fixed);
            iterate(b0, p, constraint, &active, &mut it)?
        }
        Err(e) => return Err(e),
    };
    // A fixed T is used as given (exp(ln T) may differ from it in the last bit).
    let t_k = match constraint {
        Constraint::Tp(t) => t,
        _ => it.ln_t.exp(),
    };
    check_range(&active, t_k)?;
    Ok(EquilibriumState::from_iterate(
        &it, &active, t_k, p, iterations, true,
    ))
}

/// Fails when `t_k` is outside the data range of a species taking part.
pub(crate) fn check_range(active: &Active, t_k: f64) -> Result<(), ThermoError> {
    for (s, &on) in SPECIES.iter().zip(&active.species) {
        if on {
            s.check_range(t_k)?;
        }
    }
    Ok(())
}
