//! Streams of frozen composition: an ideal-gas mixture of fixed species (mol/kg) with the NASA
//! polynomial properties of [`crate::thermo`], and the one-dimensional relations the engine's
//! processes need on it (stagnation, isentropic expansion to a pressure or an area).
//!
//! Frozen composition between the places where the chemistry is solved (the rocket chamber and
//! nozzle, the burner exit) is the usual one-dimensional engine model (Heiser & Pratt 1994,
//! §4.2; Shapiro 1953, ch. 8: "chemical composition unchanged"). Real cp(T) is kept: the
//! isentrope is s(T, p) = const with the mixture's entropy, not p ∝ T^(γ/(γ−1)).

use super::ArccError;
use crate::constants::R_UNIVERSAL_J_MOL_K;
use crate::thermo::data::{N_SPECIES, SPECIES};
use crate::thermo::mixture::{frozen_from_sums, frozen_properties};
use crate::thermo::species::{nasa7, P_REF_PA};
use crate::thermo::FrozenProperties;
use serde::{Deserialize, Serialize};

/// Temperatures the polynomials are used within (K): the species data's range with slack.
pub(super) const T_MIN_K: f64 = 60.0;
const T_MAX_K: f64 = 6000.0;
/// Newton on temperature: |Δ ln T| below this (1e-12 relative in T).
const T_TOLERANCE: f64 = 1e-12;
/// Newton iterations: the h(T) and s(T) curves are smooth and monotonic, 6–10 suffice.
const MAX_ITERATIONS: usize = 60;

/// A gas of fixed composition (mol of each species per kg).
///
/// The NASA polynomials are linear in their coefficients and all species join their two
/// ranges at 1000 K, so the mixture's cp/R, h/(RT) and s/R per kg are the polynomials of the
/// mole-weighted coefficient sums: one evaluation instead of one per species (the frozen
/// properties cost one logarithm instead of 19). The sums are formed once, when the gas is
/// made; [`Gas::at`] agrees with the species-by-species sum of
/// [`crate::thermo::mixture`] to rounding (checked by a test).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "Composition", into = "Composition")]
pub struct Gas {
    moles_per_kg: [f64; N_SPECIES],
    /// Σ nᵢ aᵢ of the low (T < 1000 K) and high ranges.
    low: [f64; 7],
    high: [f64; 7],
    /// Σ nᵢ (mol/kg).
    n_sum: f64,
    /// The entropy of mixing, −Σ nᵢ ln(nᵢ/Σn) (per R, per kg).
    mixing_s_r: f64,
}

/// Where all species data join their two polynomial ranges (K); [`Gas::new`] relies on it.
const T_MID_K: f64 = 1000.0;

/// The serialized form of a [`Gas`]: its composition alone.
#[derive(Clone, Serialize, Deserialize)]
struct Composition {
    #[serde(with = "serde_arrays")]
    moles_per_kg: [f64; N_SPECIES],
}

impl From<Composition> for Gas {
    fn from(c: Composition) -> Self {
        Gas::new(c.moles_per_kg)
    }
}

impl From<Gas> for Composition {
    fn from(g: Gas) -> Self {
        Composition {
            moles_per_kg: g.moles_per_kg,
        }
    }
}

mod serde_arrays {
    //! Fixed-size arrays longer than serde's built-in 32 as sequences.
    use super::N_SPECIES;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(a: &[f64; N_SPECIES], s: S) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; N_SPECIES], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        v.try_into()
            .map_err(|_| serde::de::Error::custom("wrong number of species"))
    }
}

/// A one-dimensional stream: static state, speed and mass flow.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Flow {
    /// The composition.
    pub gas: Gas,
    /// Static temperature (K).
    pub t_k: f64,
    /// Static pressure (Pa).
    pub p_pa: f64,
    /// Axial speed (m/s).
    pub v_m_s: f64,
    /// Mass flow (kg/s).
    pub mass_flow_kg_s: f64,
}

impl Gas {
    /// The gas of `moles_per_kg` (not renormalised).
    pub fn new(moles_per_kg: [f64; N_SPECIES]) -> Self {
        let (mut low, mut high) = ([0.0; 7], [0.0; 7]);
        let n_sum: f64 = moles_per_kg.iter().sum();
        let mut mixing_s_r = 0.0;
        for (sp, &n) in SPECIES.iter().zip(&moles_per_kg) {
            debug_assert_eq!(
                sp.t_mid_k, T_MID_K,
                "{} joins its ranges elsewhere",
                sp.name
            );
            if n > 0.0 {
                for j in 0..7 {
                    low[j] += n * sp.low[j];
                    high[j] += n * sp.high[j];
                }
                mixing_s_r -= n * (n / n_sum).ln();
            }
        }
        Self {
            moles_per_kg,
            low,
            high,
            n_sum,
            mixing_s_r,
        }
    }

    /// Moles of each species per kg of gas (the order of [`crate::thermo::data::SPECIES`]).
    pub fn moles_per_kg(&self) -> &[f64; N_SPECIES] {
        &self.moles_per_kg
    }

    /// Mass-weighted blend: `w_a` kg of `a` with `w_b` kg of `b`, per kg.
    pub fn blend(a: &Gas, w_a: f64, b: &Gas, w_b: f64) -> Gas {
        let w = w_a + w_b;
        let mut n = [0.0; N_SPECIES];
        for (k, nk) in n.iter_mut().enumerate() {
            *nk = (a.moles_per_kg[k] * w_a + b.moles_per_kg[k] * w_b) / w;
        }
        Gas::new(n)
    }

    /// Frozen properties at (T, p) (T clamped to the data's 60–6000 K).
    pub fn at(&self, t_k: f64, p_pa: f64) -> FrozenProperties {
        let t = t_k.clamp(T_MIN_K, T_MAX_K);
        let st = nasa7(if t < T_MID_K { &self.low } else { &self.high }, t);
        let ln_p = (p_pa / P_REF_PA).ln();
        let s_r = st.s_r + self.mixing_s_r - self.n_sum * ln_p;
        frozen_from_sums(self.n_sum, st.cp_r, st.h_rt, s_r, t, p_pa)
    }

    /// The mole-weighted NASA coefficient sums for T (K) clamped to the data, and that T.
    pub(crate) fn sums_at(&self, t_k: f64) -> (&[f64; 7], f64) {
        let t = t_k.clamp(T_MIN_K, T_MAX_K);
        (if t < T_MID_K { &self.low } else { &self.high }, t)
    }

    /// The same properties summed species by species ([`crate::thermo::mixture`]): the
    /// reference [`Gas::at`] is checked against.
    pub fn at_by_species(&self, t_k: f64, p_pa: f64) -> FrozenProperties {
        frozen_properties(&self.moles_per_kg, t_k.clamp(T_MIN_K, T_MAX_K), p_pa)
    }

    /// The specific gas constant R/W (J/(kg K)).
    pub fn gas_constant_j_kg_k(&self) -> f64 {
        R_UNIVERSAL_J_MOL_K * self.n_sum
    }

    /// The temperature at which the specific enthalpy is `h_j_kg` (Newton, h' = cp).
    pub fn t_from_h(&self, h_j_kg: f64, t_guess_k: f64) -> Result<f64, ArccError> {
        self.solve_t(t_guess_k, |t| {
            let f = self.at(t, 1e5);
            (f.enthalpy_j_kg - h_j_kg, f.cp_j_kg_k * t)
        })
    }

    /// The temperature at which the entropy at `p_pa` is `s_j_kg_k` (Newton, ds/dlnT = cp).
    pub fn t_from_s(&self, s_j_kg_k: f64, p_pa: f64, t_guess_k: f64) -> Result<f64, ArccError> {
        self.solve_t(t_guess_k, |t| {
            let f = self.at(t, p_pa);
            (f.entropy_j_kg_k - s_j_kg_k, f.cp_j_kg_k)
        })
    }

    /// Newton in ln T on `f(T) = (residual, d residual / d ln T)`.
    fn solve_t(&self, guess: f64, f: impl Fn(f64) -> (f64, f64)) -> Result<f64, ArccError> {
        let (lo, hi) = (T_MIN_K.ln(), T_MAX_K.ln());
        let mut ln_t = guess.clamp(T_MIN_K, T_MAX_K).ln();
        for _ in 0..MAX_ITERATIONS {
            let (r, slope) = f(ln_t.exp());
            let step = (-r / slope).clamp(-0.5, 0.5);
            let next = (ln_t + step).clamp(lo, hi);
            // Pinned at a bound of the data: the state lies beyond it.
            if next == ln_t && (next == lo || next == hi) {
                return Err(ArccError::Unreachable {
                    what: "a temperature outside 60..6000 K",
                });
            }
            ln_t = next;
            if step.abs() < T_TOLERANCE {
                return Ok(ln_t.exp());
            }
        }
        Err(ArccError::NotConverged {
            what: "frozen-gas temperature",
        })
    }
}

impl Flow {
    /// Frozen properties of the static state.
    pub fn props(&self) -> FrozenProperties {
        self.gas.at(self.t_k, self.p_pa)
    }

    /// Flow area ṁ/(ρV) (m²); infinite for a flow at rest.
    pub fn area_m2(&self) -> f64 {
        let rho_v = self.props().density_kg_m3 * self.v_m_s;
        if rho_v > 0.0 {
            self.mass_flow_kg_s / rho_v
        } else {
            f64::INFINITY
        }
    }

    /// Mach number with the frozen speed of sound.
    pub fn mach(&self) -> f64 {
        self.v_m_s / self.props().speed_of_sound_m_s
    }

    /// Total specific enthalpy h + V²/2 (J/kg).
    pub fn total_enthalpy_j_kg(&self) -> f64 {
        self.props().enthalpy_j_kg + 0.5 * self.v_m_s * self.v_m_s
    }

    /// Impulse function p A + ṁ V (N), eq. 2.4.1.4, for the area `area_m2`.
    pub fn impulse_n(&self, area_m2: f64) -> f64 {
        self.p_pa * area_m2 + self.mass_flow_kg_s * self.v_m_s
    }

    /// The same stream brought isentropically to the pressure `p_pa` (expansion or
    /// compression, frozen composition): T from s(T, p) = s, V from h + V²/2 = h0. Fails when
    /// the stream's total enthalpy cannot reach that pressure (V² < 0).
    pub fn isentropic_to(&self, p_pa: f64) -> Result<Flow, ArccError> {
        let f = self.props();
        let h0 = f.enthalpy_j_kg + 0.5 * self.v_m_s * self.v_m_s;
        let t = self.gas.t_from_s(f.entropy_j_kg_k, p_pa, self.t_k)?;
        let h = self.gas.at(t, p_pa).enthalpy_j_kg;
        let v2 = 2.0 * (h0 - h);
        if v2 < 0.0 {
            return Err(ArccError::Unreachable {
                what: "isentropic pressure beyond the stagnation pressure",
            });
        }
        Ok(Flow {
            t_k: t,
            p_pa,
            v_m_s: v2.sqrt(),
            ..*self
        })
    }

    /// Stagnation temperature and pressure (K, Pa): the isentrope to V = 0
    /// (`isentrope::stagnation`).
    pub fn stagnation(&self) -> Result<(f64, f64), ArccError> {
        super::isentrope::stagnation(self)
    }

    /// The stagnation state of a stream of `gas`: at rest at (T0, p0), mass flow
    /// `mass_flow_kg_s` (the start of every isentrope of that stream).
    pub fn at_rest(gas: Gas, t0_k: f64, p0_pa: f64, mass_flow_kg_s: f64) -> Flow {
        Flow {
            gas,
            t_k: t0_k,
            p_pa: p0_pa,
            v_m_s: 0.0,
            mass_flow_kg_s,
        }
    }

    /// A stream of `gas` at rest at (T0, p0) with mass flow `mass_flow_kg_s`, brought
    /// isentropically to the static pressure `p_pa` (below p0).
    pub fn from_stagnation(
        gas: Gas,
        t0_k: f64,
        p0_pa: f64,
        mass_flow_kg_s: f64,
        p_pa: f64,
    ) -> Result<Flow, ArccError> {
        Flow::at_rest(gas, t0_k, p0_pa, mass_flow_kg_s).isentropic_to(p_pa)
    }

    /// The isentropic sonic state of this stream (the throat of its stream tube), by a root
    /// in T on its isentrope (`isentrope::sonic`).
    pub fn sonic(&self) -> Result<Flow, ArccError> {
        super::isentrope::sonic(self)
    }
}

/// Which of the two isentropic states of a given mass flux.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Branch {
    /// Subsonic.
    Subsonic,
    /// Supersonic.
    Supersonic,
}

pub use super::isentrope::at_area;

#[cfg(test)]
mod tests {
    use super::*;

    /// The blended-coefficient properties equal the species-by-species sum to rounding
    /// (1e-12 relative: a few ulps of sums of 19 terms of either sign), on both ranges.
    #[test]
    fn blended_properties_match_species_sum() {
        let mut n = [0.0; N_SPECIES];
        for (k, nk) in n.iter_mut().enumerate() {
            *nk = if k % 3 == 0 { 0.0 } else { 1.0 + k as f64 };
        }
        let g = Gas::new(n);
        for t in [70.0, 300.0, 999.0, 1000.0, 2500.0, 5900.0] {
            for p in [10.0, 1e5, 3e7] {
                let (a, b) = (g.at(t, p), g.at_by_species(t, p));
                for (x, y) in [
                    (a.cp_j_kg_k, b.cp_j_kg_k),
                    (a.enthalpy_j_kg, b.enthalpy_j_kg),
                    (a.entropy_j_kg_k, b.entropy_j_kg_k),
                    (a.speed_of_sound_m_s, b.speed_of_sound_m_s),
                    (a.density_kg_m3, b.density_kg_m3),
                ] {
                    assert!(
                        (x - y).abs() <= 1e-12 * y.abs().max(1.0),
                        "T {t} p {p}: {x} {y}"
                    );
                }
            }
        }
    }
}
