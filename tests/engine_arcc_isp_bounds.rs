//! The ARCC engine's Isp along q = 50 kPa against its bounds: the same rockets alone below, the
//! ideal H2/air ramjet (and, where that leaves the species data, the energy bound) above.

use arcc::engine::arcc::Warm;
use arcc::engine::{ArccEngine, ArccParams};

#[path = "common/arcc_inputs.rs"]
mod arcc_inputs;
use arcc_inputs::inputs;

/// The ideal H2/air ramjet's fuel specific impulse (s) at M∞, p∞, T∞: the air (and the fuel,
/// preheated with it, which only raises the bound) compressed without loss to the free-stream
/// stagnation state (γ = 1.4), burned to equilibrium at φ = 1, and expanded in shifting equilibrium to
/// p∞ (thermo core: `equilibrium_hp`, `equilibrium_sp`). F per kg of air = (1 + f)Ve − V0.
fn ideal_ramjet_isp_s(mach: f64, p_pa: f64, t_k: f64) -> f64 {
    use arcc::thermo::{equilibrium_hp, equilibrium_sp, h2_air_reactants};
    let v0 = mach * (1.4 * 287.05 * t_k).sqrt();
    let mix = h2_air_reactants(1.0).unwrap();
    let f = 0.029_16; // stoichiometric H2/air by mass
                      // The free-stream stagnation state (calorically perfect air, NACA 1135 eqs. 43-44).
    let t0 = t_k * (1.0 + 0.2 * mach * mach);
    let p0 = p_pa * (1.0 + 0.2 * mach * mach).powf(3.5);
    let b = mix.elements().unwrap();
    let h0 = mix.enthalpy_j_kg(t0).unwrap();
    let burned = equilibrium_hp(&b, h0, p0, None).unwrap();
    let exit = equilibrium_sp(&b, burned.entropy_j_kg_k, p_pa, Some(&burned)).unwrap();
    let ve = (2.0 * (h0 - exit.enthalpy_j_kg)).sqrt();
    ((1.0 + f) * ve - v0) / (f * arcc::constants::G0_M_S2)
}

/// The energy bound of a fuel Isp (s) at M∞ and T∞, where the ideal ramjet's cannot be
/// computed (above M 10 its stagnation temperature leaves the species data, 6000 K): every
/// joule the air brings above 0 K (V0²/2 + cp T∞, cp 1004.5 J/(kg K), calorically perfect) and
/// all the fuel's heat of reaction (its lower heating value) turned into the jet's kinetic
/// energy, plus the products' sensible enthalpy from 0 to 298.15 K (at most 0.6 MJ/kg, H2O's
/// 9.9 kJ/mol over 18 g/mol: more than any species of the products). No cycle exceeds it.
fn energy_bound_isp_s(mach: f64, t_k: f64) -> f64 {
    let v0 = mach * (1.4 * 287.05 * t_k).sqrt();
    let f = 0.029_16;
    let ke = 0.5 * v0 * v0
        + 1004.5 * t_k
        + f * arcc::engine::arcc::H2_LOWER_HEATING_VALUE_J_KG
        + (1.0 + f) * 0.6e6;
    let ve = (2.0 * ke / (1.0 + f)).sqrt();
    ((1.0 + f) * ve - v0) / (f * arcc::constants::G0_M_S2)
}

/// Along q = 50 kPa the ARCC's Isp on all propellant lies between the same rockets' alone
/// (its lower bound, where the air adds thrust) and the ideal H2/air ramjet's fuel Isp (its
/// upper bound) from M 1.3 (the ram) to 10, and below the energy bound from M 10 to 12 (where
/// the ramjet's stagnation state leaves the species data).
///
/// In the ejector, below M 1.3, it is under the rockets' alone: 2.7 % at sea-level static,
/// where the augmentation is 1.005 but the coolant's hydrogen counts in the propellant, and
/// 6.3 % at worst at M 0.8, where the ram drag of the captured air outweighs what it adds
/// (augmentation 0.978), as measured on 2026-12-15. That band is asserted too: at least 0.93
/// of the rockets' alone, 0.7 % below the measured worst, so that a loss of a few percent more
/// fails here. Above it, below the ramjet's bound, where that exists (a stagnation
/// temperature of at least 300 K, the species data's floor: from M 0.5 at sea level).
#[test]
fn val_isp_between_the_rockets_and_the_ideal_ramjet() {
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    let mut warm = Warm::default();
    for i in 0..=120 {
        let mach = 0.1 * f64::from(i);
        let h = arcc::atmosphere::altitude_for_dynamic_pressure(mach, 50_000.0)
            .unwrap_or(0.0)
            .max(0.0);
        let atm = arcc::atmosphere::ussa1976(h).unwrap();
        let o = engine
            .evaluate(&inputs(mach, atm.pressure_pa, atm.temperature_k), &mut warm)
            .unwrap();
        // The rockets alone at the same p∞: thrust over augmentation, on the rockets' flow.
        let rockets = o.thrust_axial_n / o.thrust_augmentation;
        let rocket_flow = o.lox_flow_kg_s * (1.0 + 1.0 / 6.0);
        let isp_rockets = rockets / (rocket_flow * arcc::constants::G0_M_S2);
        // The upper bound, where it exists: none without flight speed, nor where the
        // ramjet's stagnation temperature is below the species data's 300 K.
        let t0 = atm.temperature_k * (1.0 + 0.2 * mach * mach);
        let bound = if mach == 0.0 || t0 < 300.0 {
            None
        } else if mach <= 10.0 {
            Some(ideal_ramjet_isp_s(mach, atm.pressure_pa, atm.temperature_k))
        } else {
            Some(energy_bound_isp_s(mach, atm.temperature_k))
        };
        if i % 10 == 0 {
            eprintln!(
                "M {mach:4.1} {:?}: Isp {:.1} s, rockets alone {isp_rockets:.1} s, bound {:.0} s (ideal ramjet to M 10, energy above)",
                o.operating_phase,
                o.specific_impulse_s,
                bound.unwrap_or(f64::NAN)
            );
        }
        if let Some(bound) = bound {
            assert!(o.specific_impulse_s < bound, "M {mach}: {bound}");
        }
        if mach < 1.3 {
            let ratio = o.specific_impulse_s / isp_rockets;
            assert!(ratio > 0.93, "M {mach}: Isp {ratio} of the rockets' alone");
        } else {
            assert!(
                bound.is_some() && o.specific_impulse_s > isp_rockets,
                "M {mach}: Isp {} not within ({isp_rockets}, {bound:?})",
                o.specific_impulse_s
            );
        }
    }
}
