//! Errors of the atmosphere model.

/// An altitude outside the model's range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AtmosphereError {
    /// The altitude is not a number.
    #[error("altitude_m is NaN: the atmosphere needs a finite geometric altitude")]
    AltitudeNaN,
    /// The altitude is below the standard's lower limit, -5 km.
    #[error("altitude_m = {altitude_m} m is below the USSA 1976 lower limit of -5000 m")]
    BelowRange {
        /// The altitude given (m).
        altitude_m: f64,
    },
    /// The altitude is above the standard's upper limit, 1000 km.
    #[error("altitude_m = {altitude_m} m is above the USSA 1976 upper limit of 1000000 m")]
    AboveRange {
        /// The altitude given (m).
        altitude_m: f64,
    },
    /// The species number densities are defined only from 86 to 1000 km.
    #[error(
        "altitude_m = {altitude_m} m is outside 86000..=1000000 m, where USSA 1976 gives species number densities"
    )]
    OutsideUpperRange {
        /// The altitude given (m).
        altitude_m: f64,
    },
}

impl crate::validation::ErrorClass for AtmosphereError {
    /// An altitude outside the standard: a smaller step does not bring it back.
    fn may_succeed_with_smaller_step(&self) -> bool {
        false
    }
}
