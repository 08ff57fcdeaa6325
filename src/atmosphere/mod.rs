//! The U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, NOAA/NASA/USAF, Washington 1976),
//! from -5 km to 1000 km geometric altitude.
//!
//! - Below 86 km: the seven geopotential layers of linear molecular-scale temperature
//!   (Table 4), geopotential altitude from geometric with r0 = 6356.766 km, and the
//!   molecular-weight ratio M/M0 of 80-86 km (Table 8), so that the temperature returned is
//!   the kinetic temperature.
//! - 86 to 1000 km: the standard's upper model: four temperature segments and the number
//!   densities of N2, O, O2, Ar, He and H from its diffusion equations, integrated once into a
//!   table and interpolated (see `upper`).
//!
//! Speed of sound: the standard tabulates it only to 86 km. Above, this module
//! defines it as sqrt(γ R* T / M) with γ = 1.4 and the local mean molar mass M, which is a
//! convention, not part of the standard (the gas is neither in equilibrium nor a continuum
//! there). Viscosity: Sutherland's law throughout; the standard itself says it is only
//! meaningful below 86 km.
//!
//! ```
//! // 20 km geometric lies in the isothermal layer of 216.65 K (11-20 km geopotential).
//! let s = arcc::atmosphere::ussa1976(20_000.0).unwrap();
//! assert!((s.temperature_k - 216.65).abs() < 1e-9);
//! ```

mod constants;
mod error;
mod lower;
mod upper;
mod upper_diffusion;
mod upper_species;
mod upper_table;
mod upper_temperature;

pub use constants::{
    gravity_m_s2, sutherland_viscosity_pa_s, AVOGADRO_PER_KMOL, BOLTZMANN_J_K, M0_KG_KMOL, R0_M,
    R_STAR_J_KMOL_K, Z7_M, Z_MAX_M, Z_MIN_M,
};
pub use error::AtmosphereError;
pub use lower::geopotential_m;
pub use upper_species::{N_SPECIES, SPECIES_NAMES};

/// State of the atmosphere at one geometric altitude.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct AtmosphereState {
    /// Kinetic temperature (K).
    pub temperature_k: f64,
    /// Pressure (Pa).
    pub pressure_pa: f64,
    /// Mass density (kg/m³).
    pub density_kg_m3: f64,
    /// Speed of sound sqrt(γ R* T / M) (m/s); above 86 km a convention (see the module doc).
    pub speed_of_sound_m_s: f64,
    /// Dynamic viscosity by Sutherland's law (Pa·s); only meaningful below 86 km.
    pub dynamic_viscosity_pa_s: f64,
    /// Mean molar mass (kg/mol).
    pub molar_mass_kg_mol: f64,
}

/// USSA 1976 at geometric altitude z (m), valid -5 km ..= 1000 km.
///
/// # Errors
/// [`AtmosphereError`] when `altitude_m` is NaN, below -5 km or above 1000 km.
pub fn ussa1976(altitude_m: f64) -> Result<AtmosphereState, AtmosphereError> {
    if altitude_m.is_nan() {
        return Err(AtmosphereError::AltitudeNaN);
    }
    if altitude_m < Z_MIN_M {
        return Err(AtmosphereError::BelowRange { altitude_m });
    }
    if altitude_m > Z_MAX_M {
        return Err(AtmosphereError::AboveRange { altitude_m });
    }
    Ok(if altitude_m <= Z7_M {
        lower::lower_atmosphere(altitude_m)
    } else {
        upper::upper_atmosphere(altitude_m)
    })
}

/// USSA 1976 like [`ussa1976`], but defined above 1000 km so that an orbit does not fail.
///
/// Above 1000 km it returns the 1000 km state with pressure and density scaled by
/// exp(-(z - 1000 km) / H), where H = R* T / (M g) is the scale height at 1000 km (T, M and g
/// of 1000 km, about 240 km'); temperature, molar mass, speed of sound and viscosity stay at
/// their 1000 km values. This is an isothermal hydrostatic extrapolation, not part of the
/// standard; at such heights the density is of order 1e-15 kg/m³ and drag is negligible.
///
/// # Errors
/// [`AtmosphereError`] when `altitude_m` is NaN or below -5 km.
pub fn ussa1976_extended(altitude_m: f64) -> Result<AtmosphereState, AtmosphereError> {
    if altitude_m > Z_MAX_M {
        let top = upper::upper_atmosphere(Z_MAX_M);
        let m_kg_kmol = top.molar_mass_kg_mol * 1e3;
        let scale_height_m =
            R_STAR_J_KMOL_K * top.temperature_k / (m_kg_kmol * gravity_m_s2(Z_MAX_M));
        let factor = (-(altitude_m - Z_MAX_M) / scale_height_m).exp();
        return Ok(AtmosphereState {
            pressure_pa: top.pressure_pa * factor,
            density_kg_m3: top.density_kg_m3 * factor,
            ..top
        });
    }
    ussa1976(altitude_m)
}

/// Number densities (1/m³) of N2, O, O2, Ar, He and H (the order of [`SPECIES_NAMES`]) at
/// geometric altitude z, 86 km ≤ z ≤ 1000 km, from the standard's diffusion equations. H is
/// zero below 150 km, as in the standard.
///
/// # Errors
/// [`AtmosphereError::OutsideUpperRange`] outside 86-1000 km (or NaN).
pub fn ussa1976_number_densities(altitude_m: f64) -> Result<[f64; N_SPECIES], AtmosphereError> {
    if !(Z7_M..=Z_MAX_M).contains(&altitude_m) {
        return Err(AtmosphereError::OutsideUpperRange { altitude_m });
    }
    Ok(upper::upper_number_densities(altitude_m))
}

/// The geometric altitude (m) at which the flight dynamic pressure q∞ = ½ γ p∞ M² (eq. 2.3.3,
/// γ = 1.4) equals `q_pa` at Mach `mach`, on the USSA 1976 between −4 km and 150 km; `None`
/// when that q needs a pressure outside it (too slow for that q even at −4 km, or a q too low).
pub fn altitude_for_dynamic_pressure(mach: f64, q_pa: f64) -> Option<f64> {
    if !(mach > 0.0 && q_pa > 0.0 && mach.is_finite() && q_pa.is_finite()) {
        return None;
    }
    let ln_q = |h: f64| {
        ussa1976(h)
            .map(|s| (0.5 * crate::constants::GAMMA_AIR * s.pressure_pa * mach * mach / q_pa).ln())
            .unwrap_or(f64::NAN)
    };
    crate::numerics::brent(ln_q, -4000.0, 150_000.0, 1e-6, 200)
        .ok()
        .map(|r| r.x)
}
