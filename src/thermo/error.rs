//! The errors of the thermochemistry core.

use crate::validation::ErrorClass;

/// Why a thermochemistry call failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ThermoError {
    /// An input is zero, negative or not finite where it must be positive.
    #[error("{name} = {value} is invalid: it must be finite and positive")]
    NotPositive {
        /// Name of the input, with its unit.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// An input is not finite.
    #[error("{name} = {value} is invalid: it must be finite")]
    NotFinite {
        /// Name of the input, with its unit.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The composition has no positive amount of any species or element.
    #[error("the composition is empty: {reason}")]
    EmptyComposition {
        /// What was missing.
        reason: String,
    },
    /// A species name is not in the species table.
    #[error("unknown species `{name}`: known species are H2, H, O, O2, OH, H2O, HO2, H2O2, N, NH, NH2, NH3, NNH, NO, NO2, N2O, HNO, N2, Ar")]
    UnknownSpecies {
        /// The name given.
        name: String,
    },
    /// A composition string could not be parsed.
    #[error("cannot parse composition `{text}`: {reason}")]
    Parse {
        /// The text given.
        text: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A temperature lies outside a species' fitted range.
    #[error("temperature_k = {temperature_k:.2} lies outside the data range {t_min_k}..{t_max_k} K of species {species}")]
    OutOfRange {
        /// Species whose range is exceeded.
        species: &'static str,
        /// The temperature, K.
        temperature_k: f64,
        /// Lower limit of the fit, K.
        t_min_k: f64,
        /// Upper limit of the fit, K.
        t_max_k: f64,
    },
    /// The equilibrium iteration did not converge. A convergence failure
    /// ([`ThermoError::is_convergence_failure`]), so through [`ErrorClass`] the FMI layer maps it
    /// to fmi2Discard.
    #[error("{problem} equilibrium did not converge in {iterations} iterations (last correction {residual:.3e})")]
    NotConverged {
        /// Which problem: "TP", "HP", "SP", a nozzle station, ...
        problem: &'static str,
        /// Iterations done.
        iterations: usize,
        /// Largest correction of the last iteration.
        residual: f64,
    },
    /// The Newton matrix was singular.
    #[error("{problem} equilibrium: singular Newton matrix at iteration {iteration}")]
    Singular {
        /// Which problem.
        problem: &'static str,
        /// Iteration at which it happened.
        iteration: usize,
    },
}

impl ThermoError {
    /// True for the errors that mean "the solver failed here" rather than "bad input":
    /// [`ThermoError::NotConverged`] and [`ThermoError::Singular`].
    pub fn is_convergence_failure(&self) -> bool {
        matches!(
            self,
            ThermoError::NotConverged { .. } | ThermoError::Singular { .. }
        )
    }
}

impl ErrorClass for ThermoError {
    /// A convergence failure may clear at another operating point; bad input never does.
    fn may_succeed_with_smaller_step(&self) -> bool {
        self.is_convergence_failure()
    }
}

/// Checks that `value` is finite and positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, ThermoError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ThermoError::NotPositive { name, value })
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, ThermoError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ThermoError::NotFinite { name, value })
    }
}
