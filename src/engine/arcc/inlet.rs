//! The inlet, ∞ → 1: the air the duct can receive and its state at station 1.
//!
//! - Subsonic flight: the free stream's stagnation state less `inlet_subsonic_recovery`; the
//!   duct swallows what the cycle asks (A∞ ≈ A1 at low speed, A∞ < A1 with spillage), up to
//!   its own choking.
//! - Supersonic flight, inlet started: the weak oblique shock of the forebody ramp at δb + α
//!   ([`crate::gasdynamics::oblique_shock()`], NACA 1135 eqs. 148–150, with the free stream's
//!   own γ ahead of the shock) gives the state at station 1. The captured air is eq. 2.3.4,
//!   ṁ1 = ρ∞V∞A1 sin σ / sin(σ − δ) (all of A1 behind the shock, the shock on or ahead of the
//!   lip), capped by the free-stream tube the lip can see, ρ∞V∞·b·(L sin δ + h cos δ) (shock
//!   inside the lip). The speed behind the shock keeps its tangential component:
//!   V1 = V∞ cos σ / cos(σ − δ) (NACA 1135 eq. 145).
//! - Detached shock (δ > θ_max) or unstarted duct: a normal shock ahead of the inlet; the
//!   pitot total pressure (NACA 1135 eq. 99) less the subsonic recovery.

use super::gas::{Flow, Gas};
use super::{ArccError, ArccParams};
use crate::gasdynamics::{normal_shock, oblique_shock, GasdynError, ShockBranch};
use serde::Serialize;

/// The free stream the engine flies in.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FreeStream {
    /// Flight Mach number.
    pub mach: f64,
    /// Ambient pressure (Pa).
    pub p_pa: f64,
    /// Ambient temperature (K).
    pub t_k: f64,
    /// Angle of attack (rad).
    pub alpha_rad: f64,
}

/// What the inlet offers the duct.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct InletState {
    /// The free stream as a flow (air, per unit mass flow).
    pub free: Flow,
    /// Free-stream stagnation temperature (K); the air's all the way to station 3.
    pub t0_k: f64,
    /// Total pressure behind a normal shock ahead of the inlet (or the subsonic recovery),
    /// for the unstarted or subsonic duct (Pa).
    pub p0_unstarted_pa: f64,
    /// The started supersonic inlet, if the ramp shock is attached.
    pub started: Option<StartedInlet>,
    /// Largest free-stream tube the lip sees, ρ∞V∞ b (L sin δ + h cos δ) (kg/s).
    pub capture_max_kg_s: f64,
}

/// A started supersonic inlet.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StartedInlet {
    /// Ramp-shock angle σ (rad).
    pub shock_angle_rad: f64,
    /// The captured air at station 1 (its mass flow is the capture).
    pub flow: Flow,
    /// Total pressure behind the ramp shock (Pa).
    pub p0_pa: f64,
    /// Total-pressure recovery p0,1/p0,∞.
    pub recovery: f64,
    /// Capture by eq. 2.3.4 before the cap (kg/s), for the checks.
    pub capture_eq_2_3_4_kg_s: f64,
}

impl StartedInlet {
    /// The captured air behind a normal shock in the duct's constant area `area_m2` (the
    /// isolator): the subsonic state with the same ṁ, I = pA + ṁV and H, in the frozen,
    /// thermally perfect air (`control_volume::frozen_exit`). A shock train that leaves the
    /// air subsonic across the whole area ends in this state, whatever its length.
    pub fn normal_shock(&self, area_m2: f64) -> Result<Flow, ArccError> {
        let f = &self.flow;
        let shocked = super::control_volume::frozen_exit(
            &f.gas,
            f.mass_flow_kg_s,
            f.impulse_n(area_m2),
            f.total_enthalpy_j_kg(),
            area_m2,
            super::gas::Branch::Subsonic,
            f.t_k,
        )?;
        Ok(shocked.flow)
    }
}

/// Dry air as a frozen gas.
pub fn air() -> Gas {
    let per_kg = crate::thermo::dry_air()
        .per_kg()
        .expect("dry air has a composition");
    Gas::new(per_kg.moles)
}

/// The inlet at `fs` for the geometry `p`.
pub fn inlet(p: &ArccParams, fs: &FreeStream, air: Gas) -> Result<InletState, ArccError> {
    // The shocks take the free stream's own ratio of specific heats (1.401 at 220 K), so that
    // they conserve momentum exactly with its speed of sound (tests/underbody_balance_val.rs).
    let props = air.at(fs.t_k, fs.p_pa);
    let (a, g) = (props.speed_of_sound_m_s, props.gamma);
    let free = Flow {
        gas: air,
        t_k: fs.t_k,
        p_pa: fs.p_pa,
        v_m_s: fs.mach * a,
        mass_flow_kg_s: 1.0,
    };
    // Above about M 11 the stagnation temperature lies beyond the species data (6000 K): the
    // calorically perfect relations (NACA 1135 eqs. 43–44) stand in; only the ejector and
    // the ram phases, which do not occur there, use the stagnation state.
    let (t0, p0) = free.stagnation().unwrap_or_else(|_| {
        let m = fs.mach;
        (
            fs.t_k * crate::gasdynamics::isentropic::t0_t(m, g),
            fs.p_pa * crate::gasdynamics::isentropic::p0_p(m, g),
        )
    });
    let rho_v = free.props().density_kg_m3 * free.v_m_s;
    let delta = (p.ramp_angle_rad + fs.alpha_rad).max(0.0);
    let lip_height = p.ramp_length_m * delta.sin() + p.capture_height_m * delta.cos();
    let capture_max = rho_v * p.capture_width_m * lip_height;
    if fs.mach <= 1.0 {
        return Ok(InletState {
            free,
            t0_k: t0,
            p0_unstarted_pa: p0 * p.inlet_subsonic_recovery,
            started: None,
            capture_max_kg_s: f64::INFINITY,
        });
    }
    let pitot = normal_shock(fs.mach, g).map_err(ArccError::from)?;
    let p0_unstarted = p0 * pitot.p02_p01 * p.inlet_subsonic_recovery;
    let started = match oblique_shock(fs.mach, delta, g, ShockBranch::Weak) {
        Ok(s) => {
            let sigma = s.beta_rad;
            let v1 = free.v_m_s * sigma.cos() / (sigma - delta).cos();
            let h0 = free.total_enthalpy_j_kg();
            let t1 = air.t_from_h(h0 - 0.5 * v1 * v1, fs.t_k * s.t2_t1)?;
            let eq_2_3_4 = rho_v * p.duct_area_m2() * sigma.sin() / (sigma - delta).sin();
            Some(StartedInlet {
                shock_angle_rad: sigma,
                flow: Flow {
                    gas: air,
                    t_k: t1,
                    p_pa: fs.p_pa * s.p2_p1,
                    v_m_s: v1,
                    mass_flow_kg_s: eq_2_3_4.min(capture_max),
                },
                p0_pa: p0 * s.p02_p01,
                recovery: s.p02_p01,
                capture_eq_2_3_4_kg_s: eq_2_3_4,
            })
        }
        Err(GasdynError::Detached { .. }) => None,
        Err(e) => return Err(e.into()),
    };
    Ok(InletState {
        free,
        t0_k: t0,
        p0_unstarted_pa: p0_unstarted,
        started,
        capture_max_kg_s: capture_max,
    })
}
