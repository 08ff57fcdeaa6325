//! Streams of frozen composition: an ideal-gas mixture of fixed species (mol/kg) with the NASA
//! polynomial properties of [`crate::thermo`], and the one-dimensional relations the engine's
//! processes need on it (stagnation, isentropic expansion to a pressure or an area).
//!
//! Frozen composition between the places where the chemistry is solved (the rocket chamber and
//! nozzle, the burner exit) is the usual one-dimensional engine model (Heiser & Pratt 1994,
//! §4.2; Shapiro 1953, ch. 8: "chemical composition unchanged"). Real cp(T) is kept: the
//! isentrope is s(T, p) = const with the mixture's entropy, not p ∝ T^(γ/(γ−1)).

use super::ArccError;
use crate::thermo::data::N_SPECIES;
use crate::thermo::mixture::frozen_properties;
use crate::thermo::FrozenProperties;
use serde::{Deserialize, Serialize};

/// Temperatures the polynomials are used within (K): the species data's range with slack.
const T_MIN_K: f64 = 60.0;
const T_MAX_K: f64 = 6000.0;
/// Newton on temperature: |Δ ln T| below this (1e-12 relative in T).
const T_TOLERANCE: f64 = 1e-12;
/// Newton iterations: the h(T) and s(T) curves are smooth and monotonic, 6–10 suffice.
const MAX_ITERATIONS: usize = 60;

/// A gas of fixed composition (mol of each species per kg).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Gas {
    /// Moles of each species per kg of gas (the order of [`crate::thermo::data::SPECIES`]).
    #[serde(with = "serde_arrays")]
    pub moles_per_kg: [f64; N_SPECIES],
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
        Self { moles_per_kg }
    }

    /// Mass-weighted blend: `w_a` kg of `a` with `w_b` kg of `b`, per kg.
    pub fn blend(a: &Gas, w_a: f64, b: &Gas, w_b: f64) -> Gas {
        let w = w_a + w_b;
        let mut n = [0.0; N_SPECIES];
        for (k, nk) in n.iter_mut().enumerate() {
            *nk = (a.moles_per_kg[k] * w_a + b.moles_per_kg[k] * w_b) / w;
        }
        Gas { moles_per_kg: n }
    }

    /// Frozen properties at (T, p).
    pub fn at(&self, t_k: f64, p_pa: f64) -> FrozenProperties {
        frozen_properties(&self.moles_per_kg, t_k.clamp(T_MIN_K, T_MAX_K), p_pa)
    }

    /// The specific gas constant R/W (J/(kg K)).
    pub fn gas_constant_j_kg_k(&self) -> f64 {
        crate::constants::R_UNIVERSAL_J_MOL_K * self.moles_per_kg.iter().sum::<f64>()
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

    /// Stagnation temperature and pressure (K, Pa): the isentrope to V = 0.
    pub fn stagnation(&self) -> Result<(f64, f64), ArccError> {
        let f = self.props();
        let h0 = f.enthalpy_j_kg + 0.5 * self.v_m_s * self.v_m_s;
        let t0 = self.gas.t_from_h(h0, self.t_k)?;
        // p0 from s(T0, p0) = s: s(T0, p) = s(T0, 1 bar) − R ln(p/1 bar).
        let s_ref = self.gas.at(t0, 1e5).entropy_j_kg_k;
        let p0 = 1e5 * ((s_ref - f.entropy_j_kg_k) / self.gas.gas_constant_j_kg_k()).exp();
        Ok((t0, p0))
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

    /// The isentropic sonic state of this stream (the throat of its stream tube).
    pub fn sonic(&self) -> Result<Flow, ArccError> {
        let (t0, p0) = self.stagnation()?;
        let rest = Flow::at_rest(self.gas, t0, p0, self.mass_flow_kg_s);
        // M(p) is monotonic along the isentrope: bracket between the p0/p of γ = 1.1 and 1.7.
        let g = self.gas.at(t0, p0).gamma;
        let guess = p0 * (2.0 / (g + 1.0)).powf(g / (g - 1.0));
        let root = crate::numerics::brent(
            |p| rest.isentropic_to(p).map(|f| f.mach() - 1.0).unwrap_or(1.0),
            0.3 * guess,
            (1.5 * guess).min(p0 * 0.999_999),
            1e-12 * p0,
            100,
        )
        .map_err(|_| ArccError::NotConverged {
            what: "sonic state",
        })?;
        rest.isentropic_to(root.x)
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

/// The stream of `gas` with stagnation state (T0, p0) and mass flow `mass_flow_kg_s` that
/// fills the area `area_m2` on `branch`; `Err(Choked)` when the area is below the sonic area.
pub fn at_area(
    gas: Gas,
    t0_k: f64,
    p0_pa: f64,
    mass_flow_kg_s: f64,
    area_m2: f64,
    branch: Branch,
) -> Result<Flow, ArccError> {
    let rest = Flow::at_rest(gas, t0_k, p0_pa, mass_flow_kg_s);
    let sonic = rest.sonic()?;
    if sonic.area_m2() > area_m2 {
        return Err(ArccError::Choked {
            station: "stream tube",
            sonic_area_m2: sonic.area_m2(),
            area_m2,
        });
    }
    let (lo, hi) = match branch {
        Branch::Subsonic => (sonic.p_pa, p0_pa * (1.0 - 1e-12)),
        Branch::Supersonic => (sonic.p_pa * 1e-7, sonic.p_pa),
    };
    // A pressure the isentrope cannot reach (below the species data) has a huge area.
    let residual = |p: f64| match rest.isentropic_to(p) {
        Ok(f) => (f.area_m2() / area_m2).ln().min(50.0),
        Err(_) => 50.0,
    };
    let root = crate::numerics::brent(residual, lo, hi, 1e-13 * p0_pa, 200).map_err(|_| {
        ArccError::NotConverged {
            what: "stream at an area",
        }
    })?;
    rest.isentropic_to(root.x)
}
