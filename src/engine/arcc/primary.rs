//! The primary stream: the strut rockets' exhaust at station 2, from the thermochemistry core.
//!
//! At construction [`crate::thermo::rocket_performance`] (equilibrium chamber, shifting-
//! equilibrium expansion; Gordon & McBride, NASA RP-1311) is tabulated over O/F and chamber
//! pressure: c*, the exit state at the rockets' own area ratio (station 2) and the vacuum
//! thrust coefficient at the engine's total area ratio A_e/A* (the pure-rocket phase, where the
//! exhaust fills the duct and the external-nozzle ramp). A call interpolates linearly in O/F and
//! ln pc. Mass flow ṁ = pc A*/c* (Sutton & Biblarz, 9th ed., eq. 3-32).

use super::gas::{Flow, Gas};
use super::ArccError;
use crate::thermo::data::N_SPECIES;
use crate::thermo::{rocket_performance, RocketInput};
use serde::{Deserialize, Serialize};

/// The O/F grid: 3 to 8 in steps of 0.25.
pub const OF_MIN: f64 = 3.0;
/// Largest tabulated O/F.
pub const OF_MAX: f64 = 8.0;
const OF_STEP: f64 = 0.25;
/// Chamber-pressure nodes between pc_min and pc_max, evenly spaced in ln pc.
const PC_NODES: usize = 5;

/// One node of the table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Node {
    cstar_m_s: f64,
    exit_p_pc: f64,
    exit_t_k: f64,
    exit_v_m_s: f64,
    exit_gas: Gas,
    exit_mach: f64,
    cf_vac: f64,
    cf_vac_total: f64,
}

/// The rockets' tabulated performance. The nodes are shared, not copied, between clones:
/// an FMU state saved every macro step (the master's rollback) clones the engine, and
/// copying the 105 nodes cost about 36 000 instructions a step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Primary {
    nodes: std::sync::Arc<[Node]>,
    ln_pc_min: f64,
    ln_pc_max: f64,
    n_of: usize,
}

/// The rockets at one operating point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrimaryState {
    /// Chamber pressure (Pa).
    pub chamber_pressure_pa: f64,
    /// Oxidizer-to-fuel mass ratio O/F.
    pub mixture_ratio: f64,
    /// Propellant flow of all rockets (kg/s).
    pub mass_flow_kg_s: f64,
    /// The exhaust at the rocket exit plane, station 2.
    pub exit: Flow,
    /// Vacuum thrust coefficient at the rockets' own area ratio.
    pub cf_vac: f64,
    /// Exit Mach number at the rockets' own area ratio (shifting equilibrium).
    pub exit_mach: f64,
    /// Vacuum thrust coefficient at the engine's total area ratio (rocket phase).
    pub cf_vac_total: f64,
}

impl Primary {
    /// Tabulates the rockets between `pc_min_pa` and `pc_max_pa` for the area ratios
    /// `rocket_area_ratio` (station 2) and `total_area_ratio` (A_e/A*; a value not above the
    /// rockets' own is the rockets' own, as for `rocket_engine`).
    pub fn new(
        pc_min_pa: f64,
        pc_max_pa: f64,
        rocket_area_ratio: f64,
        total_area_ratio: f64,
    ) -> Result<Self, ArccError> {
        let n_of = ((OF_MAX - OF_MIN) / OF_STEP).round() as usize + 1;
        let (ln_min, ln_max) = (pc_min_pa.ln(), pc_max_pa.ln().max(pc_min_pa.ln() + 1e-9));
        let mut nodes = Vec::with_capacity(n_of * PC_NODES);
        for j in 0..PC_NODES {
            let pc = (ln_min + (ln_max - ln_min) * j as f64 / (PC_NODES - 1) as f64).exp();
            for i in 0..n_of {
                let of = OF_MIN + i as f64 * OF_STEP;
                let at = |eps: f64| {
                    rocket_performance(&RocketInput::lox_lh2(pc, of, eps)).map_err(|source| {
                        ArccError::Thermo {
                            what: "rocket table",
                            source,
                        }
                    })
                };
                let own = at(rocket_area_ratio)?.shifting;
                let cf_vac_total = if total_area_ratio > rocket_area_ratio {
                    at(total_area_ratio)?.shifting.cf_vac
                } else {
                    own.cf_vac
                };
                let e = &own.exit;
                let mut n = [0.0; N_SPECIES];
                n.copy_from_slice(&e.state.moles_per_kg);
                nodes.push(Node {
                    cstar_m_s: own.cstar_m_s,
                    exit_p_pc: e.state.pressure_pa / pc,
                    exit_t_k: e.state.temperature_k,
                    exit_v_m_s: e.velocity_m_s,
                    exit_gas: Gas::new(n),
                    exit_mach: e.mach,
                    cf_vac: own.cf_vac,
                    cf_vac_total,
                });
            }
        }
        Ok(Self {
            nodes: nodes.into(),
            ln_pc_min: ln_min,
            ln_pc_max: ln_max,
            n_of,
        })
    }

    /// The rockets at chamber pressure `pc_pa` and O/F `mixture_ratio`, with total throat
    /// area `throat_area_m2`.
    pub fn at(&self, pc_pa: f64, mixture_ratio: f64, throat_area_m2: f64) -> PrimaryState {
        let x = ((mixture_ratio - OF_MIN) / OF_STEP).clamp(0.0, (self.n_of - 1) as f64);
        let i = (x.floor() as usize).min(self.n_of - 2);
        let wx = x - i as f64;
        let y = ((pc_pa.ln() - self.ln_pc_min) / (self.ln_pc_max - self.ln_pc_min)
            * (PC_NODES - 1) as f64)
            .clamp(0.0, (PC_NODES - 1) as f64);
        let j = (y.floor() as usize).min(PC_NODES - 2);
        let wy = y - j as f64;
        let node = |i: usize, j: usize| &self.nodes[j * self.n_of + i];
        let corners = [
            (node(i, j), (1.0 - wx) * (1.0 - wy)),
            (node(i + 1, j), wx * (1.0 - wy)),
            (node(i, j + 1), (1.0 - wx) * wy),
            (node(i + 1, j + 1), wx * wy),
        ];
        let mix = |f: &dyn Fn(&Node) -> f64| corners.iter().map(|(n, w)| w * f(n)).sum::<f64>();
        let mut moles = [0.0; N_SPECIES];
        for (k, m) in moles.iter_mut().enumerate() {
            *m = mix(&|n| n.exit_gas.moles_per_kg()[k]);
        }
        let cstar = mix(&|n| n.cstar_m_s);
        let mdot = pc_pa * throat_area_m2 / cstar;
        PrimaryState {
            chamber_pressure_pa: pc_pa,
            mixture_ratio,
            mass_flow_kg_s: mdot,
            exit: Flow {
                gas: Gas::new(moles),
                t_k: mix(&|n| n.exit_t_k),
                p_pa: mix(&|n| n.exit_p_pc) * pc_pa,
                v_m_s: mix(&|n| n.exit_v_m_s),
                mass_flow_kg_s: mdot,
            },
            cf_vac: mix(&|n| n.cf_vac),
            exit_mach: mix(&|n| n.exit_mach),
            cf_vac_total: mix(&|n| n.cf_vac_total),
        }
    }
}
