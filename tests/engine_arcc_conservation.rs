//! The ARCC engine's duct (stations 2 → 5) conserves mass, momentum, energy and elements.

use arcc::engine::arcc::inlet;
use arcc::engine::ArccParams;

/// Mass, momentum, energy and elements through the duct (stations 2 → 5), from the duct's
/// own station states, at an ejector, a ram and a scram point, with the burner's wall friction,
/// wall heat and transpiration coolant from its march along x. Tolerances: mass 1e-12 relative
/// (sums of the same doubles); momentum 1e-9, the mixer's and burner's root-finds on V (1e-12
/// and 1e-13 of their brackets) and the temperature Newton (1e-12) over two segments; energy
/// 1e-9, the equilibrium solver's convergence on the burner exit's enthalpy (thermo's Newton
/// stops at 1e-11, docs/thermo.md); elements 1e-12, as the issue asks from the inlet to e
/// (measured 2e-14 at worst: the Newton's last step makes the element balance round-off;
/// the air keeps its composition from 1 to 3 and the nozzle is frozen from 5 to e, so 3 → 5
/// is the whole of it).
#[test]
fn prop_duct_conserves_mass_momentum_energy_and_elements() {
    use arcc::engine::arcc::{duct, gas, primary};
    use arcc::thermo::ElementBudget;
    let p = ArccParams::DEFAULT;
    let table = primary::Primary::new(
        p.chamber_pressure_min_pa,
        p.chamber_pressure_max_pa,
        p.rocket_expansion_ratio,
        p.nozzle_exit_area_m2() / p.throat_area_m2(),
    )
    .unwrap();
    let prim = table.at(80e5, 6.0, p.throat_area_m2());
    let mut h2 = [0.0; arcc::thermo::data::N_SPECIES];
    h2[arcc::thermo::species::species_index("H2").unwrap()] = 1.0 / 2.015_88e-3;
    let hydrogen = gas::Gas::new(h2);
    // (Mach, altitude, branch, air flow (0: the started capture), p0 of the air as a share of
    // the available): the ejector at sea-level static, the ram with its inlet unstarted (the
    // pitot recovery, 1000 kg/s of the 2700 the started inlet would capture, below the
    // burner's choke) and scram.
    let cases = [
        (0.0, 0.0, gas::Branch::Subsonic, 800.0, 1.0),
        (3.0, 17_700.0, gas::Branch::Subsonic, 1000.0, 1.0),
        (8.0, 30_500.0, gas::Branch::Supersonic, 0.0, 1.0),
    ];
    for (mach, h, branch, air_kg_s, p0_share) in cases {
        let atm = arcc::atmosphere::ussa1976(h).unwrap();
        let fs = inlet::FreeStream {
            mach,
            p_pa: atm.pressure_pa,
            t_k: atm.temperature_k,
            alpha_rad: 0.0,
        };
        let inl = inlet::inlet(&p, &fs, inlet::air()).unwrap();
        let (air_at_1, air, p0) = match inl.started.filter(|_| air_kg_s == 0.0) {
            Some(s) => (s.flow, s.flow.mass_flow_kg_s, s.p0_pa * p0_share),
            None => (inl.free, air_kg_s, inl.p0_unstarted_pa),
        };
        let d = duct::DuctInputs {
            params: &p,
            primary: &prim,
            air_at_1,
            air_t0_k: inl.t0_k,
            duct_equivalence_ratio: 1.0,
            hydrogen,
        };
        let s = duct::solve(&d, air, p0, branch, 1.0, &mut Default::default()).unwrap();
        let a = p.duct_area_m2();
        let injected = s.duct_fuel_kg_s + s.coolant_kg_s;
        let rel = |x: f64, y: f64| (x / y - 1.0).abs();
        // Mass.
        let m4 = s.primary_3.mass_flow_kg_s + s.air_3.mass_flow_kg_s;
        assert!(
            rel(s.mixed_4.mass_flow_kg_s, m4) < 1e-12,
            "M {mach}: mass 3 → 4"
        );
        assert!(
            rel(s.burned_5.mass_flow_kg_s, m4 + injected) < 1e-12,
            "M {mach}: mass 4 → 5"
        );
        // Momentum: I3 − wall friction = I5 (the injected hydrogen brings no axial momentum).
        let i3 = s.air_3.p_pa * a
            + s.primary_3.mass_flow_kg_s * s.primary_3.v_m_s
            + s.air_3.mass_flow_kg_s * s.air_3.v_m_s;
        let i5 = s.burned_5.impulse_n(a);
        assert!(
            rel(i5 + s.friction_n, i3) < 1e-9,
            "M {mach}: momentum {} vs {}",
            i5 + s.friction_n,
            i3
        );
        // Energy with the wall: the stream gives Q_wall to the wall, the transpiration coolant
        // takes it from its supply at 300 K to the wall temperature and brings it back as it
        // enters: ṁ5 H5 = Σ ṁ H (3) + ṁ_fuel h_H2(300 K) + ṁ_c h_H2(T_w) − Q_wall.
        assert!(s.coolant_kg_s > 0.0 && s.burner.wall_heat_w > 0.0 && s.burner.friction_n > 0.0);
        let h_h2 = hydrogen.at(300.0, 1e5).enthalpy_j_kg;
        let h_wall = hydrogen.at(p.wall_temperature_k, 1e5).enthalpy_j_kg;
        let e_in = s.primary_3.mass_flow_kg_s * s.primary_3.total_enthalpy_j_kg()
            + s.air_3.mass_flow_kg_s * s.air_3.total_enthalpy_j_kg()
            + s.duct_fuel_kg_s * h_h2
            + s.coolant_kg_s * h_wall
            - s.burner.wall_heat_w;
        let e_out = s.burned_5.mass_flow_kg_s * s.burned_5.total_enthalpy_j_kg();
        assert!(
            (e_out - e_in).abs() < 1e-9 * e_in.abs().max(m4 * 1e6),
            "M {mach}: energy {e_out} vs {e_in}"
        );
        // The march's own frozen exit closes the same balance to its accuracy (1e-7 per step
        // on T and V over tens of steps: 1e-5 of the flux scale ṁ·1 MJ/kg).
        let e_march = s.burned_5.mass_flow_kg_s * s.burner.exit_total_enthalpy_j_kg;
        assert!(
            (e_march - e_in).abs() < 1e-5 * m4 * 1e6,
            "M {mach}: marched energy {e_march} vs {e_in}"
        );
        eprintln!(
            "M {mach}: coolant {:.2} kg/s ({:.3} %), wall heat {:.1} MW, burner friction {:.0} N",
            s.coolant_kg_s,
            100.0 * s.coolant_kg_s / s.burned_5.mass_flow_kg_s,
            s.burner.wall_heat_w * 1e-6,
            s.burner.friction_n
        );
        // Elements: H, O, N, Ar.
        let budget = |g: &gas::Gas| ElementBudget::from_moles_per_kg(g.moles_per_kg()).mol_per_kg;
        let (bp, ba, bh, b5) = (
            budget(&s.primary_3.gas),
            budget(&s.air_3.gas),
            budget(&hydrogen),
            budget(&s.burned_5.gas),
        );
        for k in 0..4 {
            let inflow = bp[k] * s.primary_3.mass_flow_kg_s
                + ba[k] * s.air_3.mass_flow_kg_s
                + bh[k] * injected;
            let outflow = b5[k] * s.burned_5.mass_flow_kg_s;
            assert!(
                (outflow - inflow).abs() <= 1e-12 * inflow.max(1e-3),
                "M {mach}: element {k}: {outflow} vs {inflow}"
            );
        }
    }
}
