//! The errors of the gas-dynamic relations.

use crate::numerics::RootError;
use thiserror::Error;

/// Why a gas-dynamic relation has no answer.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum GasdynError {
    /// An input outside the relation's domain; `what` names it and its domain.
    #[error("{what}: {value} is out of range")]
    OutOfRange {
        /// The input and its domain, for example `"mach1 (must be at least 1)"`.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// The flow deflection exceeds the largest that an attached oblique shock can give.
    #[error("the shock is detached: the deflection exceeds theta_max = {theta_max_rad} rad")]
    Detached {
        /// The detachment (largest) deflection angle at this Mach number, rad.
        theta_max_rad: f64,
    },
    /// The iteration inside a relation failed.
    #[error("root finding failed: {0}")]
    Numerics(#[from] RootError),
}

impl GasdynError {
    /// A smaller step (of an integrator or a co-simulation) may help: true for numerical
    /// failures, false for inputs outside a relation's domain and for a detached shock, which
    /// are physical states that the caller must handle.
    pub fn may_retry(&self) -> bool {
        matches!(self, GasdynError::Numerics(_))
    }
}

/// `Ok(gamma)` if `gamma` is a ratio of specific heats, `1 < γ < ∞`.
pub(crate) fn check_gamma(gamma: f64) -> Result<f64, GasdynError> {
    if gamma.is_finite() && gamma > 1.0 {
        Ok(gamma)
    } else {
        Err(GasdynError::OutOfRange {
            what: "gamma (must exceed 1)",
            value: gamma,
        })
    }
}

/// `Ok(mach)` if `mach` is finite and at least `min`.
pub(crate) fn check_mach(what: &'static str, mach: f64, min: f64) -> Result<f64, GasdynError> {
    if mach.is_finite() && mach >= min {
        Ok(mach)
    } else {
        Err(GasdynError::OutOfRange { what, value: mach })
    }
}
