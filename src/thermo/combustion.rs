//! Air/H2 combustion: adiabatic flames over any equivalence ratio. (The ARCC engine mixes its
//! streams in its own control volumes, `engine::arcc::control_volume`.)

use super::equilibrium::{equilibrium_hp, EquilibriumState};
use super::error::{positive, ThermoError};
use super::mixture::{dry_air, Mixture};
use super::species::species_index;

/// H2 and dry air at equivalence ratio `phi`: 2·φ mol of H2 per mol of O2 in the air.
pub fn h2_air_reactants(phi: f64) -> Result<Mixture, ThermoError> {
    let phi = positive("equivalence_ratio", phi)?;
    let mut m = dry_air();
    let o2 = m.moles[species_index("O2").unwrap_or(3)];
    m.moles[species_index("H2").unwrap_or(0)] = 2.0 * phi * o2;
    Ok(m)
}

/// Adiabatic, constant-pressure H2/air flame: reactants at `reactant_temperature_k`,
/// equivalence ratio `phi` (tested from 0.2 to 8), pressure `pressure_pa`.
pub fn h2_air_flame(
    phi: f64,
    reactant_temperature_k: f64,
    pressure_pa: f64,
    warm: Option<&EquilibriumState>,
) -> Result<EquilibriumState, ThermoError> {
    let reactants = h2_air_reactants(phi)?;
    let h = reactants.enthalpy_j_kg(reactant_temperature_k)?;
    equilibrium_hp(&reactants.elements()?, h, pressure_pa, warm)
}
