//! The upper atmosphere, 86 to 1000 km: the standard's kinetic temperature and the number
//! densities of N2, O, O2, Ar, He and H from its diffusion equations (interpolated from the
//! table built once), giving p = n k T and ρ = Σ n_i M_i / N_A.

use super::constants::{
    speed_of_sound_m_s, sutherland_viscosity_pa_s, AVOGADRO_PER_KMOL, BOLTZMANN_J_K,
};
use super::upper_species::N_SPECIES;
use super::upper_table::{table, LN_N_TOTAL, LN_RHO};
use super::upper_temperature::temperature_and_gradient;
use super::AtmosphereState;

/// The atmosphere at geometric altitude z, for 86 km ≤ z ≤ 1000 km (not checked here).
#[inline]
pub fn upper_atmosphere(z_m: f64) -> AtmosphereState {
    let t = table();
    let (temperature_k, _) = temperature_and_gradient(z_m);
    let n_per_m3 = t.ln_quantity(LN_N_TOTAL, z_m).exp();
    let density_kg_m3 = t.ln_quantity(LN_RHO, z_m).exp();
    let molar_mass_kg_kmol = density_kg_m3 * AVOGADRO_PER_KMOL / n_per_m3;
    AtmosphereState {
        temperature_k,
        pressure_pa: n_per_m3 * BOLTZMANN_J_K * temperature_k,
        density_kg_m3,
        speed_of_sound_m_s: speed_of_sound_m_s(temperature_k, molar_mass_kg_kmol),
        dynamic_viscosity_pa_s: sutherland_viscosity_pa_s(temperature_k),
        molar_mass_kg_mol: molar_mass_kg_kmol * 1e-3,
    }
}

/// Number densities (1/m³) of N2, O, O2, Ar, He and H at z, 86 km ≤ z ≤ 1000 km.
pub fn upper_number_densities(z_m: f64) -> [f64; N_SPECIES] {
    let t = table();
    std::array::from_fn(|i| t.ln_quantity(i, z_m).exp())
}
