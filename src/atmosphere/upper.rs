//! The upper atmosphere, 86 to 1000 km. TEMPORARY: isothermal extrapolation of the 86 km
//! state; the standard's diffusion model replaces it.

use super::constants::{gravity_m_s2, R_STAR_J_KMOL_K, Z7_M};
use super::lower::lower_atmosphere;
use super::AtmosphereState;

/// The atmosphere at geometric altitude z, for 86 km < z ≤ 1000 km.
pub fn upper_atmosphere(z_m: f64) -> AtmosphereState {
    let base = lower_atmosphere(Z7_M);
    let scale_height_m =
        R_STAR_J_KMOL_K * base.temperature_k / (base.molar_mass_kg_mol * 1e3 * gravity_m_s2(Z7_M));
    let factor = (-(z_m - Z7_M) / scale_height_m).exp();
    AtmosphereState {
        pressure_pa: base.pressure_pa * factor,
        density_kg_m3: base.density_kg_m3 * factor,
        ..base
    }
}
