//! The ARCC engine's errors. Choking is a physical state that the closures use, not a failure:
//! it reaches the caller only when no phase closes.

use crate::thermo::ThermoError;

/// What can go wrong in an evaluation. Choking is a physical state that the closures use,
/// not a failure: it reaches the caller only when no phase closes.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ArccError {
    /// A parameter or input outside its range.
    #[error(transparent)]
    Invalid(#[from] crate::validation::InvalidValue),
    /// The thermochemistry failed.
    #[error("{what}: {source}")]
    Thermo {
        /// Where.
        what: &'static str,
        /// The cause.
        source: ThermoError,
    },
    /// A compressible-flow relation was asked outside its range.
    #[error("gas dynamics: {0}")]
    Gasdyn(#[from] crate::gasdynamics::GasdynError),
    /// A root-find did not converge or was not bracketed.
    #[error("root finder: {0}")]
    Root(#[from] crate::numerics::RootError),
    /// An iteration did not converge.
    #[error("{what} did not converge")]
    NotConverged {
        /// Which iteration.
        what: &'static str,
    },
    /// A state no isentrope reaches.
    #[error("{what}")]
    Unreachable {
        /// What was asked.
        what: &'static str,
    },
    /// A stream tube narrower than its sonic area (aerodynamic choking).
    #[error("{station} is choked: sonic area {sonic_area_m2} m2 > {area_m2} m2")]
    Choked {
        /// Where.
        station: &'static str,
        /// The stream's sonic area.
        sonic_area_m2: f64,
        /// The area it has.
        area_m2: f64,
    },
    /// The burner's heat and mass exceed what the constant-area duct passes.
    #[error("thermal choking (margin {margin})")]
    ThermalChoke {
        /// (I − I*)/I < 0.
        margin: f64,
    },
}

impl crate::validation::ErrorClass for ArccError {
    /// Bad parameters or inputs and states no phase can reach: no; a solver that did not
    /// converge: yes (the next inputs may lie closer to the last solution).
    fn may_succeed_with_smaller_step(&self) -> bool {
        match self {
            ArccError::Invalid(_) | ArccError::Unreachable { .. } => false,
            ArccError::Thermo { source, .. } => source.may_succeed_with_smaller_step(),
            ArccError::Gasdyn(e) => e.may_retry(),
            ArccError::Root(_) | ArccError::NotConverged { .. } => true,
            ArccError::Choked { .. } | ArccError::ThermalChoke { .. } => false,
        }
    }
}
