//! Adopted constants of the U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, Part 1).
//!
//! The standard works in kilomoles; so does this module internally. Values are the standard's,
//! not CODATA's, so that the tables are reproduced. Standard gravity g0 and γ = 1.4, which the
//! standard shares with the rest of the core, come from [`crate::constants`].

pub use crate::constants::G0_M_S2;
/// Effective Earth radius r0 for geopotential altitude (m).
pub const R0_M: f64 = 6_356_766.0;
/// Universal gas constant R* (J/(kmol·K)).
pub const R_STAR_J_KMOL_K: f64 = 8_314.32;
/// Sea-level mean molar mass M0 (kg/kmol).
pub const M0_KG_KMOL: f64 = 28.9644;
/// Boltzmann constant k (J/K).
pub const BOLTZMANN_J_K: f64 = 1.380_622e-23;
/// Avogadro constant N_A (1/kmol).
pub const AVOGADRO_PER_KMOL: f64 = 6.022_169e26;
use crate::constants::GAMMA_AIR;
/// Sutherland constant β (kg/(s·m·K^½)).
pub const SUTHERLAND_BETA: f64 = 1.458e-6;
/// Sutherland temperature S (K).
pub const SUTHERLAND_S_K: f64 = 110.4;
/// Sea-level pressure P0 (Pa).
pub const P0_PA: f64 = 101_325.0;
/// Sea-level temperature T0 (K).
pub const T0_K: f64 = 288.15;

/// Lowest geometric altitude of the standard (m).
pub const Z_MIN_M: f64 = -5_000.0;
/// Geometric altitude where the lower (geopotential) model hands over to the upper one (m).
pub const Z7_M: f64 = 86_000.0;
/// Highest geometric altitude of the standard (m).
pub const Z_MAX_M: f64 = 1_000_000.0;

/// Gravity at geometric altitude z (m/s²), inverse square with r0.
#[inline]
pub fn gravity_m_s2(z_m: f64) -> f64 {
    let ratio = R0_M / (R0_M + z_m);
    G0_M_S2 * ratio * ratio
}

/// Speed of sound sqrt(γ R* T / M) (m/s) for kinetic temperature T and molar mass M
/// (kg/kmol).
#[inline]
pub fn speed_of_sound_m_s(temperature_k: f64, molar_mass_kg_kmol: f64) -> f64 {
    (GAMMA_AIR * R_STAR_J_KMOL_K * temperature_k / molar_mass_kg_kmol).sqrt()
}

/// Dynamic viscosity of air by Sutherland's law β T^{3/2} / (T + S) (Pa·s), with the USSA 1976
/// constants (NOAA-S/T 76-1562, eq. 51); the one definition, used by the aerodynamics' skin
/// friction too.
#[inline]
pub fn sutherland_viscosity_pa_s(temperature_k: f64) -> f64 {
    SUTHERLAND_BETA * temperature_k * temperature_k.sqrt() / (temperature_k + SUTHERLAND_S_K)
}
