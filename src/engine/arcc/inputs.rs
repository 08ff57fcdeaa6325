//! The engine's inputs: their ranges, and at a flight state of the standard atmosphere the
//! one way the benches, examples and tests build "full throttle on a line of constant q".

use super::ArccInputs;
use crate::atmosphere::{altitude_for_dynamic_pressure, ussa1976, AtmosphereError};

/// The rockets' O/F of the full-throttle states (the rocket engines' design value).
pub const DESIGN_MIXTURE_RATIO: f64 = 6.0;

impl ArccInputs {
    /// Full throttle, O/F [`DESIGN_MIXTURE_RATIO`] and duct equivalence ratio 1 at Mach
    /// `mach` and angle of attack `alpha_rad`, in the US Standard Atmosphere 1976 at
    /// `altitude_m`.
    pub fn full_throttle_at(
        mach: f64,
        altitude_m: f64,
        alpha_rad: f64,
    ) -> Result<Self, AtmosphereError> {
        let atm = ussa1976(altitude_m)?;
        Ok(ArccInputs {
            mach,
            ambient_pressure_pa: atm.pressure_pa,
            ambient_temperature_k: atm.temperature_k,
            alpha_rad,
            throttle: 1.0,
            mixture_ratio: DESIGN_MIXTURE_RATIO,
            duct_equivalence_ratio: 1.0,
        })
    }

    /// [`ArccInputs::full_throttle_at`] on the line of constant dynamic pressure `q_pa`
    /// ([`altitude_for_dynamic_pressure`]), at sea level where that line lies below it (at
    /// low Mach, where no altitude gives that q, sea level too).
    pub fn full_throttle_on_q(
        mach: f64,
        q_pa: f64,
        alpha_rad: f64,
    ) -> Result<Self, AtmosphereError> {
        let h = altitude_for_dynamic_pressure(mach, q_pa)
            .unwrap_or(0.0)
            .max(0.0);
        Self::full_throttle_at(mach, h, alpha_rad)
    }

    /// Each input within its range, or the error that names it.
    pub(super) fn check(&self) -> Result<(), crate::validation::InvalidValue> {
        use crate::validation::require;
        require(
            "mach",
            self.mach,
            (0.0..=40.0).contains(&self.mach),
            "must be within 0..40",
        )?;
        require(
            "ambient_pressure_pa",
            self.ambient_pressure_pa,
            self.ambient_pressure_pa >= 0.0,
            "must not be negative",
        )?;
        require(
            "ambient_temperature_k",
            self.ambient_temperature_k,
            self.ambient_temperature_k > 100.0 && self.ambient_temperature_k < 3000.0,
            "must be within 100..3000 K",
        )?;
        require(
            "alpha_rad",
            self.alpha_rad,
            self.alpha_rad.abs() <= std::f64::consts::PI,
            "must be within ±π rad",
        )?;
        require(
            "throttle",
            self.throttle,
            (0.0..=1.0).contains(&self.throttle),
            "must be within 0..1",
        )?;
        require(
            "mixture_ratio",
            self.mixture_ratio,
            (super::primary::OF_MIN..=super::primary::OF_MAX).contains(&self.mixture_ratio),
            "must be within 3..8",
        )?;
        require(
            "duct_equivalence_ratio",
            self.duct_equivalence_ratio,
            (0.0..=4.0).contains(&self.duct_equivalence_ratio),
            "must be within 0..4",
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn on_q_line_has_that_q_and_sea_level_below_it() {
        let x = ArccInputs::full_throttle_on_q(4.0, 50_000.0, 0.05).unwrap();
        let q = 0.5 * crate::constants::GAMMA_AIR * x.ambient_pressure_pa * 16.0;
        assert!((q / 50_000.0 - 1.0).abs() < 1e-6, "{q}");
        let still = ArccInputs::full_throttle_on_q(0.0, 50_000.0, 0.0).unwrap();
        assert_eq!(
            still.ambient_pressure_pa,
            ussa1976(0.0).unwrap().pressure_pa
        );
        assert_eq!((still.throttle, still.mixture_ratio), (1.0, 6.0));
    }
}
