//! Ideal-gas mixtures of the species table: compositions, element budgets and frozen
//! properties (cp, h, s, g, molar mass, γ, speed of sound).

use super::data::{N_SPECIES, SPECIES};
use super::error::{positive, ThermoError};
use super::species::{molar_masses_kg_mol, species_index, N_ELEMENTS, P_REF_PA};
use crate::constants::R_UNIVERSAL_J_MOL_K;

/// Amounts of each species (any consistent unit: mol, mol/kg, or mole fractions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mixture {
    /// Amount of each species, in table order ([`super::data::SPECIES`]).
    pub moles: [f64; N_SPECIES],
}

/// Moles of each element per kilogram of mixture, in the order of
/// [`super::species::ELEMENTS`] (H, O, N, Ar).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementBudget {
    /// mol of element per kg of mixture.
    pub mol_per_kg: [f64; N_ELEMENTS],
}

/// Frozen (fixed-composition) properties of a mixture at (T, p).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrozenProperties {
    /// Temperature, K.
    pub temperature_k: f64,
    /// Pressure, Pa.
    pub pressure_pa: f64,
    /// Mean molar mass, kg/mol.
    pub molar_mass_kg_mol: f64,
    /// Specific heat at constant pressure, J/(kg K).
    pub cp_j_kg_k: f64,
    /// Specific enthalpy (including enthalpies of formation), J/kg.
    pub enthalpy_j_kg: f64,
    /// Specific entropy, J/(kg K).
    pub entropy_j_kg_k: f64,
    /// Specific Gibbs energy h - T s, J/kg.
    pub gibbs_j_kg: f64,
    /// Ratio of specific heats cp/cv.
    pub gamma: f64,
    /// Frozen speed of sound, m/s.
    pub speed_of_sound_m_s: f64,
    /// Density, kg/m3.
    pub density_kg_m3: f64,
}

/// Dry air without CO2: mole fractions of N2, O2 and Ar of the U.S. Standard Atmosphere 1976
/// (NOAA-S/T 76-1562, Table 3: 0.78084, 0.209476, 0.00934), renormalised to sum to one.
pub fn dry_air() -> Mixture {
    let (n2, o2, ar) = (0.78084, 0.209_476, 0.009_34);
    let sum = n2 + o2 + ar;
    let mut m = Mixture::empty();
    m.set("N2", n2 / sum);
    m.set("O2", o2 / sum);
    m.set("Ar", ar / sum);
    m
}

impl Mixture {
    /// A mixture with no species.
    pub fn empty() -> Self {
        Mixture {
            moles: [0.0; N_SPECIES],
        }
    }

    fn set(&mut self, name: &str, value: f64) {
        if let Some(i) = species_index(name) {
            self.moles[i] = value;
        }
    }

    /// Builds a mixture from (species name, moles) pairs; amounts of a repeated name add up.
    pub fn from_moles(pairs: &[(&str, f64)]) -> Result<Self, ThermoError> {
        let mut m = Mixture::empty();
        for &(name, n) in pairs {
            let i = species_index(name).ok_or_else(|| ThermoError::UnknownSpecies {
                name: name.to_string(),
            })?;
            if !(n.is_finite() && n >= 0.0) {
                return Err(ThermoError::Parse {
                    text: format!("{name}={n}"),
                    reason: "an amount must be finite and not negative".into(),
                });
            }
            m.moles[i] += n;
        }
        m.check_not_empty()?;
        Ok(m)
    }

    /// Parses `"H2=2,O2=1"` (species=moles, comma separated).
    pub fn parse(text: &str) -> Result<Self, ThermoError> {
        let mut pairs = Vec::new();
        for item in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let (name, value) = item.split_once('=').ok_or_else(|| ThermoError::Parse {
                text: text.to_string(),
                reason: format!("`{item}` is not of the form NAME=MOLES"),
            })?;
            let n: f64 = value.trim().parse().map_err(|_| ThermoError::Parse {
                text: text.to_string(),
                reason: format!("`{value}` is not a number"),
            })?;
            pairs.push((name.trim(), n));
        }
        if pairs.is_empty() {
            return Err(ThermoError::EmptyComposition {
                reason: format!("no species in `{text}`"),
            });
        }
        Mixture::from_moles(&pairs)
    }

    fn check_not_empty(&self) -> Result<f64, ThermoError> {
        let total: f64 = self.moles.iter().sum();
        if total > 0.0 {
            Ok(total)
        } else {
            Err(ThermoError::EmptyComposition {
                reason: "no species has a positive amount".into(),
            })
        }
    }

    /// Mole fractions.
    pub fn mole_fractions(&self) -> Result<[f64; N_SPECIES], ThermoError> {
        let total = self.check_not_empty()?;
        Ok(self.moles.map(|n| n / total))
    }

    /// Mean molar mass, kg/mol.
    pub fn molar_mass_kg_mol(&self) -> Result<f64, ThermoError> {
        let x = self.mole_fractions()?;
        Ok(x.iter()
            .zip(molar_masses_kg_mol())
            .map(|(x, m)| x * m)
            .sum())
    }

    /// The same mixture scaled to mol per kg.
    pub fn per_kg(&self) -> Result<Mixture, ThermoError> {
        let x = self.mole_fractions()?;
        let m = self.molar_mass_kg_mol()?;
        Ok(Mixture {
            moles: x.map(|x| x / m),
        })
    }

    /// Moles of each element per kg of this mixture.
    pub fn elements(&self) -> Result<ElementBudget, ThermoError> {
        let per_kg = self.per_kg()?;
        let mut b = [0.0; N_ELEMENTS];
        for (s, n) in SPECIES.iter().zip(per_kg.moles) {
            for (bk, &a) in b.iter_mut().zip(&s.atoms) {
                *bk += f64::from(a) * n;
            }
        }
        Ok(ElementBudget { mol_per_kg: b })
    }

    /// Frozen properties at `t_k` and `p_pa`; fails outside a present species' data range.
    pub fn properties(&self, t_k: f64, p_pa: f64) -> Result<FrozenProperties, ThermoError> {
        let t_k = positive("temperature_k", t_k)?;
        let p_pa = positive("pressure_pa", p_pa)?;
        let per_kg = self.per_kg()?;
        for (s, &n) in SPECIES.iter().zip(&per_kg.moles) {
            if n > 0.0 {
                s.check_range(t_k)?;
            }
        }
        Ok(frozen_properties(&per_kg.moles, t_k, p_pa))
    }

    /// Specific enthalpy at `t_k`, J/kg.
    pub fn enthalpy_j_kg(&self, t_k: f64) -> Result<f64, ThermoError> {
        Ok(self.properties(t_k, P_REF_PA)?.enthalpy_j_kg)
    }
}

/// Frozen properties of `n` (mol/kg, all non-negative, sum > 0) at (T, p), unchecked.
pub(crate) fn frozen_properties(n: &[f64; N_SPECIES], t_k: f64, p_pa: f64) -> FrozenProperties {
    let n_sum: f64 = n.iter().sum();
    let ln_p = (p_pa / P_REF_PA).ln();
    let (mut cp_r, mut h_rt, mut s_r) = (0.0, 0.0, 0.0);
    for (s, &nj) in SPECIES.iter().zip(n) {
        if nj > 0.0 {
            let st = s.standard(t_k);
            cp_r += nj * st.cp_r;
            h_rt += nj * st.h_rt;
            s_r += nj * (st.s_r - (nj / n_sum).ln() - ln_p);
        }
    }
    frozen_from_sums(n_sum, cp_r, h_rt, s_r, t_k, p_pa)
}

/// The frozen properties per kg from the mixture's sums over its species (mol/kg): Σn, Σn cp/R,
/// Σn h/(RT) and Σn s/R (mixing and pressure terms included), at (T, p).
pub(crate) fn frozen_from_sums(
    n_sum: f64,
    cp_r: f64,
    h_rt: f64,
    s_r: f64,
    t_k: f64,
    p_pa: f64,
) -> FrozenProperties {
    let cp = cp_r * R_UNIVERSAL_J_MOL_K;
    let h = h_rt * R_UNIVERSAL_J_MOL_K * t_k;
    let s = s_r * R_UNIVERSAL_J_MOL_K;
    let gamma = cp / (cp - n_sum * R_UNIVERSAL_J_MOL_K);
    let m = 1.0 / n_sum;
    FrozenProperties {
        temperature_k: t_k,
        pressure_pa: p_pa,
        molar_mass_kg_mol: m,
        cp_j_kg_k: cp,
        enthalpy_j_kg: h,
        entropy_j_kg_k: s,
        gibbs_j_kg: h - t_k * s,
        gamma,
        speed_of_sound_m_s: (gamma * R_UNIVERSAL_J_MOL_K * t_k / m).sqrt(),
        density_kg_m3: p_pa * m / (R_UNIVERSAL_J_MOL_K * t_k),
    }
}

impl ElementBudget {
    /// Mass-weighted blend of two budgets: `w_a` kg of `a` with `w_b` kg of `b`, per kg.
    pub fn blend(a: &ElementBudget, w_a: f64, b: &ElementBudget, w_b: f64) -> ElementBudget {
        let w = w_a + w_b;
        let mut out = [0.0; N_ELEMENTS];
        for (k, o) in out.iter_mut().enumerate() {
            *o = (a.mol_per_kg[k] * w_a + b.mol_per_kg[k] * w_b) / w;
        }
        ElementBudget { mol_per_kg: out }
    }

    /// Element budget of a composition already in mol/kg.
    pub fn from_moles_per_kg(n: &[f64; N_SPECIES]) -> ElementBudget {
        let mut b = [0.0; N_ELEMENTS];
        for (s, &nj) in SPECIES.iter().zip(n) {
            for (bk, &a) in b.iter_mut().zip(&s.atoms) {
                *bk += f64::from(a) * nj;
            }
        }
        ElementBudget { mol_per_kg: b }
    }

    /// Fails when no element has a positive finite amount.
    pub fn check(&self) -> Result<(), ThermoError> {
        if self.mol_per_kg.iter().any(|b| !b.is_finite() || *b < 0.0) {
            return Err(ThermoError::EmptyComposition {
                reason: format!(
                    "element amounts {:?} mol/kg are not all finite and >= 0",
                    self.mol_per_kg
                ),
            });
        }
        if self.mol_per_kg.iter().all(|&b| b <= 0.0) {
            return Err(ThermoError::EmptyComposition {
                reason: "no element has a positive amount".into(),
            });
        }
        Ok(())
    }
}
