//! The isentrope of a frozen stream walked in temperature: the sonic state and the state
//! that fills an area, each by one root in T.
//!
//! On the isentrope of entropy s and total enthalpy h0 the state at a temperature T is
//! explicit: the ideal-gas entropy s(T, p) = s(T, p_ref) − R ln(p/p_ref) gives
//! p(T) = p_ref exp((s(T, p_ref) − s)/R), and V(T)² = 2 (h0 − h(T)) (Shapiro 1953, ch. 4,
//! with real cp(T)). A root in T thus costs one property evaluation per iterate, where a
//! root in p needs T from s(T, p) = s by Newton at each one
//! ([`super::gas::Flow::isentropic_to`]).

use super::gas::{Branch, Flow, Gas};
use super::ArccError;
use crate::thermo::species::P_REF_PA;

/// Brent's tolerance on T, relative to the stagnation temperature (1e-13: the pressure to
/// about 4e-13 of itself, as the roots in p were).
const T_REL_TOL: f64 = 1e-13;

/// The isentrope of a stream.
struct Isentrope {
    gas: Gas,
    mass_flow_kg_s: f64,
    entropy_j_kg_k: f64,
    total_enthalpy_j_kg: f64,
    gas_constant: f64,
}

/// A state on the isentrope: its pressure, V², and the frozen properties at T (cp, h, γ,
/// speed of sound do not depend on p).
struct Point {
    t_k: f64,
    p_pa: f64,
    v2: f64,
    gamma: f64,
}

impl Isentrope {
    fn of(f: &Flow) -> Self {
        let props = f.props();
        Isentrope {
            gas: f.gas,
            mass_flow_kg_s: f.mass_flow_kg_s,
            entropy_j_kg_k: props.entropy_j_kg_k,
            total_enthalpy_j_kg: props.enthalpy_j_kg + 0.5 * f.v_m_s * f.v_m_s,
            gas_constant: f.gas.gas_constant_j_kg_k(),
        }
    }

    fn at(&self, t_k: f64) -> Point {
        let f = self.gas.at(t_k, P_REF_PA);
        Point {
            t_k,
            p_pa: P_REF_PA * ((f.entropy_j_kg_k - self.entropy_j_kg_k) / self.gas_constant).exp(),
            v2: 2.0 * (self.total_enthalpy_j_kg - f.enthalpy_j_kg),
            gamma: f.gamma,
        }
    }

    /// The mass flux ρV at a point (kg/(m² s)); 0 at or above the stagnation temperature.
    fn flux(&self, pt: &Point) -> f64 {
        pt.p_pa / (self.gas_constant * pt.t_k) * pt.v2.max(0.0).sqrt()
    }

    fn flow(&self, pt: &Point) -> Flow {
        Flow {
            gas: self.gas,
            t_k: pt.t_k,
            p_pa: pt.p_pa,
            v_m_s: pt.v2.max(0.0).sqrt(),
            mass_flow_kg_s: self.mass_flow_kg_s,
        }
    }

    /// The stagnation temperature (K).
    fn t0(&self, t_guess: f64) -> Result<f64, ArccError> {
        self.gas.t_from_h(self.total_enthalpy_j_kg, t_guess)
    }

    /// The sonic temperature: V² = γ R T, below T0 (M rises monotonically as T falls).
    fn sonic_t(&self, t0: f64) -> Result<f64, ArccError> {
        let excess = |t: f64| {
            let pt = self.at(t);
            pt.v2 - pt.gamma * self.gas_constant * t
        };
        // T*/T0 = 2/(γ+1): 0.75 at γ = 5/3, 0.95 at γ = 1.1.
        crate::numerics::brent(excess, 0.5 * t0, t0, T_REL_TOL * t0, 100)
            .map(|r| r.x)
            .map_err(|_| ArccError::NotConverged {
                what: "sonic state",
            })
    }
}

/// The stagnation temperature and pressure (K, Pa) of the stream `f`: its isentrope at V = 0.
pub fn stagnation(f: &Flow) -> Result<(f64, f64), ArccError> {
    let ise = Isentrope::of(f);
    let t0 = ise.t0(f.t_k)?;
    Ok((t0, ise.at(t0).p_pa))
}

/// The isentropic sonic state of the stream `f` (the throat of its stream tube).
pub fn sonic(f: &Flow) -> Result<Flow, ArccError> {
    let ise = Isentrope::of(f);
    let t0 = ise.t0(f.t_k)?;
    let t = ise.sonic_t(t0)?;
    Ok(ise.flow(&ise.at(t)))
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
    let ise = Isentrope::of(&Flow::at_rest(gas, t0_k, p0_pa, mass_flow_kg_s));
    let t_s = ise.sonic_t(t0_k)?;
    let sonic = ise.at(t_s);
    let target = mass_flow_kg_s / area_m2;
    let sonic_area = mass_flow_kg_s / ise.flux(&sonic);
    if sonic_area > area_m2 {
        return Err(ArccError::Choked {
            station: "stream tube",
            sonic_area_m2: sonic_area,
            area_m2,
        });
    }
    // ln(A/area) = ln(target/ρV): negative at the throat, rising to +∞ at rest (subsonic)
    // and as T falls toward the data's floor (supersonic), capped at 50.
    let residual = |t: f64| {
        let g = ise.flux(&ise.at(t));
        if g > 0.0 {
            (target / g).ln().min(50.0)
        } else {
            50.0
        }
    };
    let (lo, hi) = match branch {
        Branch::Subsonic => (t_s, t0_k),
        Branch::Supersonic => (super::gas::T_MIN_K, t_s),
    };
    let root = crate::numerics::brent(residual, lo, hi, T_REL_TOL * t0_k, 200).map_err(|_| {
        ArccError::NotConverged {
            what: "stream at an area",
        }
    })?;
    Ok(ise.flow(&ise.at(root.x)))
}
