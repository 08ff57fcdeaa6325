//! The pure-rocket phase: no air, the rockets' exhaust filling the duct and the ramp.

use super::gas;
use super::outputs::{ArccOutputs, Station};
use super::primary::PrimaryState;
use super::{ArccEngine, ArccInputs};
use crate::constants::G0_M_S2;

impl ArccEngine {
    /// The pure-rocket phase: the exhaust fills the duct and the ramp (total area ratio
    /// A_e/A*, shifting equilibrium from the table), F = Cf,vac pc A* − p∞ A_e, floored at the
    /// rockets' own thrust at their exit (the flow separates from a ramp it cannot fill).
    pub(super) fn rocket(&self, prim: &PrimaryState, x: &ArccInputs, alone: f64) -> ArccOutputs {
        let p = &self.params;
        let a_e = p.nozzle_exit_area_m2();
        let full = prim.cf_vac_total * prim.chamber_pressure_pa * p.throat_area_m2()
            - x.ambient_pressure_pa * a_e;
        let thrust = full.max(alone).max(0.0);
        let lox = prim.mass_flow_kg_s * x.mixture_ratio / (1.0 + x.mixture_ratio);
        let lh2 = prim.mass_flow_kg_s - lox;
        // The frozen jet at the ramp's end, for the jet-interference outputs.
        let exit = prim
            .exit
            .isentropic_to(prim.exit.p_pa * 1e-3)
            .ok()
            .and_then(|_| {
                let (t0, p0) = prim.exit.stagnation().ok()?;
                gas::at_area(
                    prim.exit.gas,
                    t0,
                    p0,
                    prim.mass_flow_kg_s,
                    a_e,
                    gas::Branch::Supersonic,
                )
                .ok()
            })
            .unwrap_or(prim.exit);
        let mut o = ArccOutputs::off();
        o.thrust_axial_n = thrust;
        o.thrust_moment_nm = thrust * p.thrust_offset_m;
        o.propellant_flow_kg_s = prim.mass_flow_kg_s;
        o.lox_flow_kg_s = lox;
        o.lh2_flow_kg_s = lh2;
        o.specific_impulse_s = thrust / (prim.mass_flow_kg_s * G0_M_S2);
        o.thrust_augmentation = if alone > 0.0 { thrust / alone } else { 1.0 };
        o.chamber_pressure_pa = prim.chamber_pressure_pa;
        o.nozzle_exit_pressure_ratio = (exit.p_pa / x.ambient_pressure_pa.max(1e-300)).min(1e6);
        o.nozzle_exit_mach = exit.mach();
        o.nozzle_separated = alone > full;
        o.stations[2] = Station::of("2 rocket", &prim.exit, p.rocket_exit_area_m2());
        o.stations[7] = Station::of("e", &exit, a_e);
        o
    }
}
