//! One species: its NASA 7-coefficient polynomials, atoms and molar mass.

use super::data::{N_SPECIES, SPECIES};
use super::error::ThermoError;

/// Reference pressure of the polynomial fits, Pa (1 atm, the GRI-Mech/CHEMKIN standard state).
pub const P_REF_PA: f64 = 101_325.0;

/// Elements of the species set, in the order of [`SpeciesData::atoms`].
pub const ELEMENTS: [&str; N_ELEMENTS] = ["H", "O", "N", "Ar"];

/// Number of elements.
pub const N_ELEMENTS: usize = 4;

/// Atomic masses, kg/mol, in the order of [`ELEMENTS`] (the IUPAC conventional values used by
/// Cantera 3.2.0, so that molar masses agree with the Cantera reference tests).
pub const ATOMIC_MASS_KG_MOL: [f64; N_ELEMENTS] = [1.008e-3, 15.999e-3, 14.007e-3, 39.95e-3];

/// Slack below a fit's lower limit that is still accepted, K. The GRI fits of N2 and Ar start
/// at 300 K, but like every fit they are anchored at the 298.15 K reference state, so air at
/// 298.15 K must be accepted; 2 K of extrapolation changes cp by less than 0.01 %.
pub const RANGE_SLACK_K: f64 = 2.0;

/// The data of one gas species.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeciesData {
    /// Name as in the source (Ar is spelled `Ar`).
    pub name: &'static str,
    /// Atoms of H, O, N and Ar in one molecule.
    pub atoms: [u8; N_ELEMENTS],
    /// Lower limit of the fit, K.
    pub t_min_k: f64,
    /// Temperature joining the two ranges, K.
    pub t_mid_k: f64,
    /// Upper limit of the fit, K.
    pub t_max_k: f64,
    /// Coefficients a1..a7 of the low range.
    pub low: [f64; 7],
    /// Coefficients a1..a7 of the high range.
    pub high: [f64; 7],
}

/// Dimensionless standard-state properties of one species at one temperature.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Standard {
    /// cp°/R.
    pub cp_r: f64,
    /// h°/(RT).
    pub h_rt: f64,
    /// s°/R at the reference pressure.
    pub s_r: f64,
}

impl SpeciesData {
    /// Molar mass, kg/mol.
    pub fn molar_mass_kg_mol(&self) -> f64 {
        self.atoms
            .iter()
            .zip(ATOMIC_MASS_KG_MOL)
            .map(|(&a, m)| f64::from(a) * m)
            .sum()
    }

    /// Evaluates the polynomials at `t_k`, extrapolating outside the fitted range (callers
    /// check the range with [`SpeciesData::check_range`]).
    #[inline]
    pub fn standard(&self, t_k: f64) -> Standard {
        nasa7(
            if t_k < self.t_mid_k {
                &self.low
            } else {
                &self.high
            },
            t_k,
        )
    }

    /// Fails when `t_k` lies outside the fitted range (with [`RANGE_SLACK_K`] below it).
    pub fn check_range(&self, t_k: f64) -> Result<(), ThermoError> {
        if t_k < self.t_min_k - RANGE_SLACK_K || t_k > self.t_max_k {
            return Err(ThermoError::OutOfRange {
                species: self.name,
                temperature_k: t_k,
                t_min_k: self.t_min_k,
                t_max_k: self.t_max_k,
            });
        }
        Ok(())
    }
}

/// The NASA 7-coefficient polynomials `a` at `t_k` (the forms in [`super::data`]). They are
/// linear in `a`, so a mole-weighted sum of coefficient sets gives the mixture's sums.
#[inline]
pub fn nasa7(a: &[f64; 7], t_k: f64) -> Standard {
    let t = t_k;
    let t2 = t * t;
    let t3 = t2 * t;
    let t4 = t3 * t;
    Standard {
        cp_r: a[0] + a[1] * t + a[2] * t2 + a[3] * t3 + a[4] * t4,
        h_rt: a[0]
            + a[1] * t / 2.0
            + a[2] * t2 / 3.0
            + a[3] * t3 / 4.0
            + a[4] * t4 / 5.0
            + a[5] / t,
        s_r: a[0] * t.ln() + a[1] * t + a[2] * t2 / 2.0 + a[3] * t3 / 3.0 + a[4] * t4 / 4.0 + a[6],
    }
}

/// Index of a species by name (case-sensitive, `AR` accepted for Ar).
pub fn species_index(name: &str) -> Option<usize> {
    let name = if name.eq_ignore_ascii_case("ar") {
        "Ar"
    } else {
        name
    };
    SPECIES.iter().position(|s| s.name == name)
}

/// Names of all species, in table order.
pub fn species_names() -> [&'static str; N_SPECIES] {
    SPECIES.map(|s| s.name)
}

/// Molar masses of all species, kg/mol, in table order.
pub fn molar_masses_kg_mol() -> [f64; N_SPECIES] {
    SPECIES.map(|s| s.molar_mass_kg_mol())
}
