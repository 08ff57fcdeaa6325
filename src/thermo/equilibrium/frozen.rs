//! Frozen states: a fixed composition brought to a given (T,p), (h,p) or (s,p).

use super::super::data::N_SPECIES;
use super::super::error::{finite, positive, ThermoError};
use super::super::mixture::frozen_properties;
use super::newton::{Active, Iterate, LN_X_FLOOR};
use super::state::EquilibriumState;
use super::{check_range, COLD_START_T_K};

/// Newton iterations allowed for the temperature of a frozen (h,p) or (s,p) state.
const MAX_ITERATIONS: usize = 60;
/// Convergence of ln T.
const TOLERANCE: f64 = 1e-12;

fn iterate_of(composition: &EquilibriumState, t_k: f64) -> (Iterate, Active) {
    let mut active = composition.active;
    let mut it = composition.start;
    let n_sum: f64 = composition.moles_per_kg.iter().sum();
    for j in 0..N_SPECIES {
        let n = composition.moles_per_kg[j];
        active.species[j] = n > 0.0;
        it.ln_nj[j] = if n > 0.0 {
            n.ln()
        } else {
            n_sum.ln() + LN_X_FLOOR
        };
    }
    it.ln_n = n_sum.ln();
    it.ln_t = t_k.ln();
    (it, active)
}

/// The composition of `composition` at (T, p), unreacted.
pub fn frozen_tp(
    composition: &EquilibriumState,
    temperature_k: f64,
    pressure_pa: f64,
) -> Result<EquilibriumState, ThermoError> {
    let t = positive("temperature_k", temperature_k)?;
    let p = positive("pressure_pa", pressure_pa)?;
    let (it, active) = iterate_of(composition, t);
    check_range(&active, t)?;
    Ok(EquilibriumState::from_iterate(&it, &active, t, p, 0, false))
}

/// Solves `f(T) = target` for T with f' = cp/T (enthalpy) or cp/T·T (entropy) by Newton.
fn solve_t(
    composition: &EquilibriumState,
    p_pa: f64,
    target: f64,
    use_entropy: bool,
    problem: &'static str,
) -> Result<EquilibriumState, ThermoError> {
    let p = positive("pressure_pa", p_pa)?;
    let mut ln_t = if composition.temperature_k.is_finite() {
        composition.temperature_k.ln()
    } else {
        COLD_START_T_K.ln()
    };
    let n = &composition.moles_per_kg;
    let mut residual = f64::INFINITY;
    for _ in 0..MAX_ITERATIONS {
        let t = ln_t.exp();
        let f = frozen_properties(n, t, p);
        // d h/d ln T = cp T ; d s/d ln T = cp.
        let (value, slope) = if use_entropy {
            (f.entropy_j_kg_k, f.cp_j_kg_k)
        } else {
            (f.enthalpy_j_kg, f.cp_j_kg_k * t)
        };
        let step = ((target - value) / slope).clamp(-0.5, 0.5);
        ln_t = (ln_t + step).clamp(50f64.ln(), 9000f64.ln());
        residual = step.abs();
        if residual < TOLERANCE {
            return frozen_tp(composition, ln_t.exp(), p);
        }
    }
    Err(ThermoError::NotConverged {
        problem,
        iterations: MAX_ITERATIONS,
        residual,
    })
}

/// The composition of `composition` at fixed specific enthalpy (J/kg) and pressure.
pub fn frozen_hp(
    composition: &EquilibriumState,
    enthalpy_j_kg: f64,
    pressure_pa: f64,
) -> Result<EquilibriumState, ThermoError> {
    let h = finite("enthalpy_j_kg", enthalpy_j_kg)?;
    solve_t(composition, pressure_pa, h, false, "frozen HP")
}

/// The composition of `composition` at fixed specific entropy (J/(kg K)) and pressure.
pub fn frozen_sp(
    composition: &EquilibriumState,
    entropy_j_kg_k: f64,
    pressure_pa: f64,
) -> Result<EquilibriumState, ThermoError> {
    let s = finite("entropy_j_kg_k", entropy_j_kg_k)?;
    solve_t(composition, pressure_pa, s, true, "frozen SP")
}
