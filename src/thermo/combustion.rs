//! Air/H2 combustion: adiabatic flames over any equivalence ratio, and the mixing of two
//! streams (e.g. rocket exhaust and air) to equilibrium at their combined enthalpy.

use super::equilibrium::{equilibrium_hp, EquilibriumState};
use super::error::{positive, ThermoError};
use super::mixture::{dry_air, ElementBudget, Mixture};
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

/// A stream entering a mixer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stream {
    /// Element budget, mol/kg.
    pub elements: ElementBudget,
    /// Specific enthalpy (with enthalpies of formation), J/kg.
    pub enthalpy_j_kg: f64,
    /// Mass flow, kg/s (or mass, kg: only the ratio of the two streams matters).
    pub mass_flow_kg_s: f64,
}

impl Stream {
    /// A stream with the composition and enthalpy of `state`.
    pub fn from_state(state: &EquilibriumState, mass_flow_kg_s: f64) -> Stream {
        Stream {
            elements: state.elements(),
            enthalpy_j_kg: state.enthalpy_j_kg,
            mass_flow_kg_s,
        }
    }

    /// A stream of `mixture` at `temperature_k`.
    pub fn from_mixture(
        mixture: &Mixture,
        temperature_k: f64,
        mass_flow_kg_s: f64,
    ) -> Result<Stream, ThermoError> {
        Ok(Stream {
            elements: mixture.elements()?,
            enthalpy_j_kg: mixture.enthalpy_j_kg(temperature_k)?,
            mass_flow_kg_s,
        })
    }
}

/// Mixes two streams at `pressure_pa` and brings them to equilibrium at their mass-weighted
/// enthalpy (an adiabatic mixer; kinetic energy is left to the caller).
pub fn mix_streams(
    a: &Stream,
    b: &Stream,
    pressure_pa: f64,
    warm: Option<&EquilibriumState>,
) -> Result<EquilibriumState, ThermoError> {
    for (name, m) in [
        ("mass_flow_kg_s of stream a", a.mass_flow_kg_s),
        ("mass_flow_kg_s of stream b", b.mass_flow_kg_s),
    ] {
        if !(m.is_finite() && m >= 0.0) {
            return Err(ThermoError::NotPositive { name, value: m });
        }
    }
    let total = positive("total mass_flow_kg_s", a.mass_flow_kg_s + b.mass_flow_kg_s)?;
    let elements =
        ElementBudget::blend(&a.elements, a.mass_flow_kg_s, &b.elements, b.mass_flow_kg_s);
    let h = (a.enthalpy_j_kg * a.mass_flow_kg_s + b.enthalpy_j_kg * b.mass_flow_kg_s) / total;
    equilibrium_hp(&elements, h, pressure_pa, warm)
}
