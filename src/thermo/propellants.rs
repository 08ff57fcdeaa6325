//! Propellants as fed to a combustor: one species with its inlet enthalpy.

use super::data::SPECIES;
use super::error::ThermoError;
use super::mixture::ElementBudget;
use super::species::species_index;
use crate::constants::R_UNIVERSAL_J_MOL_K;

/// One propellant: a species of the table fed at a given molar enthalpy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Propellant {
    /// Name for output, e.g. `H2(L)`.
    pub name: &'static str,
    /// Index of the species in [`super::data::SPECIES`] with the same atoms.
    pub species: usize,
    /// Molar enthalpy at the inlet (with enthalpy of formation), J/mol.
    pub enthalpy_j_mol: f64,
    /// Inlet temperature, K.
    pub temperature_k: f64,
}

/// Liquid hydrogen at its normal boiling point 20.27 K: H = -9012 J/mol relative to the
/// 298.15 K gas standard state (NASA CEA `thermo.inp`, McBride, Zehe & Gordon, NASA
/// TP-2002-211556, species `H2(L)`).
pub const LH2: Propellant = Propellant {
    name: "H2(L)",
    species: 0,
    enthalpy_j_mol: -9012.0,
    temperature_k: 20.27,
};

/// Liquid oxygen at its normal boiling point 90.17 K: H = -12979 J/mol (NASA CEA
/// `thermo.inp`, species `O2(L)`; the same value Cantera's examples use for O2(L)).
pub const LO2: Propellant = Propellant {
    name: "O2(L)",
    species: 3,
    enthalpy_j_mol: -12979.0,
    temperature_k: 90.17,
};

impl Propellant {
    /// A gaseous propellant: species `name` at `temperature_k`, enthalpy from its polynomial.
    pub fn gas(name: &'static str, temperature_k: f64) -> Result<Propellant, ThermoError> {
        let species = species_index(name).ok_or_else(|| ThermoError::UnknownSpecies {
            name: name.to_string(),
        })?;
        let t = super::error::positive("temperature_k", temperature_k)?;
        SPECIES[species].check_range(t)?;
        Ok(Propellant {
            name: SPECIES[species].name,
            species,
            enthalpy_j_mol: SPECIES[species].standard(t).h_rt * R_UNIVERSAL_J_MOL_K * t,
            temperature_k: t,
        })
    }

    /// Molar mass, kg/mol.
    pub fn molar_mass_kg_mol(&self) -> f64 {
        SPECIES[self.species].molar_mass_kg_mol()
    }

    /// Specific enthalpy, J/kg.
    pub fn enthalpy_j_kg(&self) -> f64 {
        self.enthalpy_j_mol / self.molar_mass_kg_mol()
    }

    /// Element budget, mol/kg.
    pub fn elements(&self) -> ElementBudget {
        let mut b = [0.0; super::species::N_ELEMENTS];
        for (bk, &a) in b.iter_mut().zip(&SPECIES[self.species].atoms) {
            *bk = f64::from(a) / self.molar_mass_kg_mol();
        }
        ElementBudget { mol_per_kg: b }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn liquid_constants_name_the_right_species() {
        assert_eq!(SPECIES[LH2.species].name, "H2");
        assert_eq!(SPECIES[LO2.species].name, "O2");
    }
}
