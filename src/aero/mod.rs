//! Aerodynamics of the propulsive lifting body (book §3.7–3.8), from take-off to orbit.
//!
//! [`Aerodynamics::evaluate`] gives the force and moment coefficients of a parametric
//! [`Vehicle`] for a [`FlightCondition`] (Mach, α, elevon, Reynolds number, nozzle exit state):
//!
//! | regime | Mach | model |
//! |---|---|---|
//! | subsonic | `M ≤ 0.85` | lifting surface + Prandtl–Glauert + Polhamus vortex lift ([`subsonic`]) |
//! | transonic | `0.85 < M < 1.2` | smooth blend of the two bounding solutions, with the drag rise ([`model`]) |
//! | supersonic | `1.2 ≤ M ≤ 4` | Ackeret / conical linear theory, thickness wave drag ([`supersonic`]) |
//! | supersonic–hypersonic | `4 < M < 6` | smooth blend |
//! | hypersonic | `M ≥ 6` | exact oblique-shock / Prandtl–Meyer panels with a thickness ridge ([`hypersonic`]) |
//!
//! In every regime: turbulent skin friction with compressibility ([`friction`]), base drag,
//! the blunt-nose drag, elevon effectiveness and hinge moment, and jet interference ([`jet`]).
//! Coefficients are on the reference area; `Cm` is about the centre of gravity on the reference
//! length, nose-up positive. See `docs/aero.md`.

pub mod friction;
pub mod hypersonic;
pub mod jet;
pub mod model;
pub mod panels;
pub mod subsonic;
pub mod supersonic;
pub mod vehicle;

pub use model::{Aerodynamics, Coefficients, Forces, Regime};
pub use vehicle::{Planform, Vehicle};

/// Highest Mach number accepted (beyond orbital speed in the atmosphere).
pub const MACH_MAX: f64 = 40.0;
/// Largest elevon deflection accepted (rad), 45°.
pub const ELEVON_MAX_RAD: f64 = std::f64::consts::FRAC_PI_4;

/// Why an evaluation was refused. The message names the variable and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AeroError {
    /// A flight-condition input is out of the model's envelope or not a number.
    #[error("aerodynamics input `{name}` = {value}: {reason}")]
    Input {
        /// The variable's name (with its unit suffix).
        name: &'static str,
        /// The value given.
        value: f64,
        /// Why it is refused.
        reason: &'static str,
    },
    /// A vehicle parameter is not acceptable.
    #[error("aerodynamics parameter `{name}` = {value}: {reason}")]
    Parameter {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Why it is refused.
        reason: &'static str,
    },
}

impl AeroError {
    /// An [`AeroError::Input`].
    pub fn input(name: &'static str, value: f64, reason: &'static str) -> Self {
        Self::Input {
            name,
            value,
            reason,
        }
    }

    /// An [`AeroError::Parameter`].
    pub fn parameter(name: &'static str, value: f64, reason: &'static str) -> Self {
        Self::Parameter {
            name,
            value,
            reason,
        }
    }
}

impl crate::validation::ErrorClass for AeroError {
    /// Every aerodynamics error is a refused input or parameter: a smaller step does not help.
    fn may_succeed_with_smaller_step(&self) -> bool {
        false
    }
}

/// The flight condition of one evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightCondition {
    /// Free-stream Mach number (≥ 0).
    pub mach: f64,
    /// Angle of attack (rad), within ±π/2.
    pub alpha_rad: f64,
    /// Elevon deflection (rad), trailing edge down positive, within ±[`ELEVON_MAX_RAD`].
    pub elevon_rad: f64,
    /// Free-stream static temperature (K), for the skin-friction reference temperature.
    pub ambient_temperature_k: f64,
    /// Reynolds number on the reference length (≥ 0).
    pub reynolds_number: f64,
    /// Nozzle exit static pressure over ambient pressure (0: engine off).
    pub nozzle_exit_pressure_ratio: f64,
    /// Nozzle exit Mach number (below 1: no plume).
    pub nozzle_exit_mach: f64,
}

impl FlightCondition {
    /// A condition with the engine off, at the given Mach, α, elevon, temperature and Reynolds
    /// number.
    pub fn unpowered(
        mach: f64,
        alpha_rad: f64,
        elevon_rad: f64,
        ambient_temperature_k: f64,
        reynolds_number: f64,
    ) -> Self {
        Self {
            mach,
            alpha_rad,
            elevon_rad,
            ambient_temperature_k,
            reynolds_number,
            nozzle_exit_pressure_ratio: 0.0,
            nozzle_exit_mach: 0.0,
        }
    }

    /// Checks the envelope; the error names the first bad input.
    pub fn validate(&self) -> Result<(), AeroError> {
        let finite = [
            ("mach", self.mach),
            ("alpha_rad", self.alpha_rad),
            ("elevon_rad", self.elevon_rad),
            ("ambient_temperature_k", self.ambient_temperature_k),
            ("reynolds_number", self.reynolds_number),
            (
                "nozzle_exit_pressure_ratio",
                self.nozzle_exit_pressure_ratio,
            ),
            ("nozzle_exit_mach", self.nozzle_exit_mach),
        ];
        for (name, v) in finite {
            if !v.is_finite() {
                return Err(AeroError::input(name, v, "not a finite number"));
            }
        }
        if !(0.0..=MACH_MAX).contains(&self.mach) {
            return Err(AeroError::input("mach", self.mach, "must lie in [0, 40]"));
        }
        if self.alpha_rad.abs() > std::f64::consts::FRAC_PI_2 {
            return Err(AeroError::input(
                "alpha_rad",
                self.alpha_rad,
                "angle of attack beyond ±90° (±1.5708 rad)",
            ));
        }
        if self.elevon_rad.abs() > ELEVON_MAX_RAD {
            return Err(AeroError::input(
                "elevon_rad",
                self.elevon_rad,
                "elevon deflection beyond ±45° (±0.7854 rad)",
            ));
        }
        if self.ambient_temperature_k <= 0.0 {
            return Err(AeroError::input(
                "ambient_temperature_k",
                self.ambient_temperature_k,
                "must be positive",
            ));
        }
        let non_negative = [
            ("reynolds_number", self.reynolds_number),
            (
                "nozzle_exit_pressure_ratio",
                self.nozzle_exit_pressure_ratio,
            ),
            ("nozzle_exit_mach", self.nozzle_exit_mach),
        ];
        for (name, v) in non_negative {
            if v < 0.0 {
                return Err(AeroError::input(name, v, "must not be negative"));
            }
        }
        Ok(())
    }
}

/// `3x² − 2x³` on `x` clamped to [0, 1]: the C¹ weight of the regime blends (except the
/// supersonic–hypersonic one, [`ramp_c1`]).
#[inline]
pub fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// A C¹ weight on `x` clamped to [0, 1] that is linear over `[a, 1 − a]` and quadratic at
/// both ends: its largest slope is `1/(1 − a)`, against `1.5` for [`smoothstep`]. The
/// supersonic–hypersonic blend uses it with `a = 0.1`, so that where the two solutions differ
/// most (α 35°, where linear theory's CL is 75 % off the panels'), no 0.01 step of Mach
/// changes CL by 0.5 % (issue 11): 0.56 % with the smoothstep.
#[inline]
pub fn ramp_c1(x: f64, a: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    let k = 2.0 * a * (1.0 - a);
    if x < a {
        x * x / k
    } else if x > 1.0 - a {
        1.0 - (1.0 - x) * (1.0 - x) / k
    } else {
        (x - 0.5 * a) / (1.0 - a)
    }
}
