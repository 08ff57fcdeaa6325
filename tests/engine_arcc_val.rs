//! The ARCC engine core (`arcc::engine::arcc`) against outside truth: the capture of eq. 2.3.4
//! against an oblique-shock continuity computed here from NACA 1135, the vacuum limit against
//! the thermochemistry core's rocket with the same total expansion, sea-level static
//! operation, and finite outputs over the envelope.

use arcc::engine::arcc::{inlet, ArccInputs, EjectorConstraint, Warm};
use arcc::engine::{ArccEngine, ArccParams, OperatingPhase};
use arcc::thermo::{rocket_performance, RocketInput};

#[path = "common/shock.rs"]
mod shock;

fn inputs(mach: f64, p_pa: f64, t_k: f64) -> ArccInputs {
    ArccInputs {
        mach,
        ambient_pressure_pa: p_pa,
        ambient_temperature_k: t_k,
        alpha_rad: 0.0,
        throttle: 1.0,
        mixture_ratio: 6.0,
        duct_equivalence_ratio: 1.0,
    }
}

/// Eq. 2.3.4 is continuity across the ramp shock: ρ1V1 = ρ∞V∞ sin σ / sin(σ − δ). Here ρ1/ρ∞
/// comes from the normal-Mach relation (NACA 1135 eq. 128 with M∞ sin σ) and V1/V∞ from the
/// conserved tangential speed (eq. 145), σ from the θ–β–M relation (eq. 139) solved by
/// bisection in this test. Tolerance 1e-9: both sides are closed forms; the engine's σ is
/// solved to 1e-12 and its ρ1 comes from the same γ, the free stream's own (1.401 at 220 K).
#[test]
fn val_capture_eq_2_3_4_is_oblique_shock_continuity() {
    let p = ArccParams::DEFAULT;
    let g = inlet::air().at(220.0, 2000.0).gamma;
    for &(mach, alpha_deg) in &[(3.0, 0.0), (6.0, 2.0), (10.0, 4.0), (12.0, -2.0)] {
        let fs = inlet::FreeStream {
            mach,
            p_pa: 2000.0,
            t_k: 220.0,
            alpha_rad: f64::to_radians(alpha_deg),
        };
        let st = inlet::inlet(&p, &fs, inlet::air()).unwrap();
        let s = st
            .started
            .unwrap_or_else(|| panic!("M {mach}: no attached ramp shock"));
        let delta = p.ramp_angle_rad + fs.alpha_rad;
        // θ(β) from NACA 1135 eq. 139; weak root by bisection between the Mach angle and 60°.
        let beta = shock::weak_shock_angle(mach, delta, g);
        let mn = mach * beta.sin();
        let rho_ratio = (g + 1.0) * mn * mn / ((g - 1.0) * mn * mn + 2.0);
        let v_ratio = beta.cos() / (beta - delta).cos();
        let rho_v_inf = st.free.props().density_kg_m3 * st.free.v_m_s;
        let independent = rho_v_inf * rho_ratio * v_ratio * p.duct_area_m2();
        let rel = (s.capture_eq_2_3_4_kg_s / independent - 1.0).abs();
        assert!(
            rel < 1e-9,
            "M {mach}: eq. 2.3.4 {} vs {independent}",
            s.capture_eq_2_3_4_kg_s
        );
    }
}

/// Above the atmosphere the engine is its rockets expanding into the duct and the ramp: thrust
/// and Isp match the thermochemistry core's rocket with the total area ratio A_e/A* (shifting
/// equilibrium). Tolerance 1 % (the issue's), for the table's interpolation between nodes.
#[test]
fn val_vacuum_limit_is_the_rocket_with_the_total_expansion() {
    let p = ArccParams::DEFAULT;
    let engine = ArccEngine::new(p).unwrap();
    for &(throttle, of) in &[(1.0, 6.0), (0.55, 5.25), (0.3, 6.7)] {
        let mut x = inputs(20.0, 0.5, 250.0);
        x.throttle = throttle;
        x.mixture_ratio = of;
        let o = engine.evaluate(&x, &mut Warm::default()).unwrap();
        assert_eq!(o.operating_phase, OperatingPhase::Rocket);
        assert_eq!(o.air_flow_kg_s, 0.0);
        let pc = throttle * p.chamber_pressure_max_pa;
        let eps = p.nozzle_exit_area_m2() / p.throat_area_m2();
        let mut input = RocketInput::lox_lh2(pc, of, eps);
        input.ambient_pressure_pa = 0.5;
        let r = rocket_performance(&input).unwrap().shifting;
        let isp_rel = o.specific_impulse_s / r.isp_ambient_s - 1.0;
        let thrust = r.cf_ambient * pc * p.throat_area_m2();
        let f_rel = o.thrust_axial_n / thrust - 1.0;
        assert!(
            isp_rel.abs() < 0.01 && f_rel.abs() < 0.01,
            "τ {throttle} O/F {of}: Isp {isp_rel:+.2e}, F {f_rel:+.2e}"
        );
    }
}

/// Sea-level static: the ejector entrains air, and the duct's burning gives more thrust than
/// the same rockets alone (augmentation > 1).
#[test]
fn val_sea_level_static_ejector_augments_thrust() {
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    let o = engine
        .evaluate(&inputs(0.0, 101_325.0, 288.15), &mut Warm::default())
        .unwrap();
    assert_eq!(o.operating_phase, OperatingPhase::Ejector);
    let ratio = o.air_flow_kg_s / (o.lox_flow_kg_s + o.lh2_flow_kg_s);
    eprintln!(
        "sea-level static: augmentation {:.4}, entrained air / propellant {ratio:.3}, {:?}",
        o.thrust_augmentation, o.constraint
    );
    assert!(o.thrust_augmentation > 1.0, "{}", o.thrust_augmentation);
    assert!(ratio > 0.1);
}

/// Random states of the envelope (M 0–25, 0–150 km, throttle 0–1, α −10…+20°, O/F 3–8): every
/// output finite, or a named error. Counts of each phase are printed (10 000 states, about 2 s
/// in release: ejector 95, ram 210 (most of them the ejector's closure reported as the ram
/// with its inlet unstarted), scram 1358, rocket 8337, named errors 0; one dual-mode exit).
#[test]
fn prop_envelope_gives_finite_outputs_or_a_named_error() {
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut counts = [0usize; 5];
    let mut unexpanded = 0;
    for _ in 0..10_000 {
        let h = 150_000.0 * rnd();
        let atm = arcc::atmosphere::ussa1976(h).unwrap();
        let x = ArccInputs {
            mach: 25.0 * rnd(),
            ambient_pressure_pa: atm.pressure_pa,
            ambient_temperature_k: atm.temperature_k,
            alpha_rad: f64::to_radians(-10.0 + 30.0 * rnd()),
            throttle: rnd(),
            mixture_ratio: 3.0 + 5.0 * rnd(),
            duct_equivalence_ratio: 1.0,
        };
        match engine.evaluate(&x, &mut Warm::default()) {
            Ok(o) => {
                let v = serde_json::to_value(&o).unwrap();
                for (k, val) in v.as_object().unwrap() {
                    if let Some(f) = val.as_f64() {
                        assert!(f.is_finite(), "{k} = {f} at {x:?}");
                    }
                }
                counts[o.operating_phase as usize] += 1;
                // A subsonic exit leaves the duct at p∞; a jet still above p∞ at the duct's
                // end must expand on the ramp. The two exceptions are the dual-mode states the
                // 1-D model does not resolve (a shock inside the burner): the ram's normal-shock
                // fallback, and the ejector at the Fabri limit whose supersonic burner chokes.
                let e = &o.stations[7];
                if o.air_flow_kg_s > 0.0
                    && e.p_pa > x.ambient_pressure_pa * (1.0 + 1e-6)
                    && e.area_m2 <= o.stations[6].area_m2
                {
                    assert!(
                        matches!(
                            o.constraint,
                            EjectorConstraint::NormalShock | EjectorConstraint::FabriLimit
                        ),
                        "{:?} {:?}: the exit leaves at {} Pa, above p∞, unexpanded, at {x:?}",
                        o.operating_phase,
                        o.constraint,
                        e.p_pa
                    );
                    unexpanded += 1;
                }
            }
            Err(e) => {
                assert!(!e.to_string().is_empty());
                if counts[4] < 3 {
                    eprintln!("named error at {x:?}: {e}");
                }
                counts[4] += 1;
            }
        }
    }
    eprintln!(
        "ejector {}, ram {}, scram {}, rocket {}, errors {}; dual-mode exits left unexpanded {unexpanded}",
        counts[0], counts[1], counts[2], counts[3], counts[4]
    );
}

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
/// upper bound) from M 1.5 to 10, and below the energy bound from M 10 to 12 (where the
/// ramjet's stagnation state leaves the species data). Below M 1.5 it falls under the
/// rockets' by up to 4 % (examples/engine_map/README.md): below M 1.2 the ram drag of the
/// captured air outweighs what it adds (augmentation 0.978 at worst), and up to M 1.5 the
/// coolant's and the duct fuel's hydrogen, counted in the propellant, outweigh the
/// augmentation of 1.03-1.06. Printed here, not asserted.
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
        if i % 10 == 0 {
            let bound = if mach == 0.0 {
                f64::NAN // no fuel Isp bound without flight speed
            } else if mach <= 10.0 {
                ideal_ramjet_isp_s(mach, atm.pressure_pa, atm.temperature_k)
            } else {
                energy_bound_isp_s(mach, atm.temperature_k)
            };
            eprintln!(
                "M {mach:4.1} {:?}: Isp {:.1} s, rockets alone {isp_rockets:.1} s, bound {bound:.0} s (ideal ramjet to M 10, energy above)",
                o.operating_phase, o.specific_impulse_s
            );
        }
        if (1.5..=12.0).contains(&mach) {
            let bound = if mach <= 10.0 {
                ideal_ramjet_isp_s(mach, atm.pressure_pa, atm.temperature_k)
            } else {
                energy_bound_isp_s(mach, atm.temperature_k)
            };
            assert!(
                o.specific_impulse_s > isp_rockets && o.specific_impulse_s < bound,
                "M {mach}: Isp {} not within ({isp_rockets}, {bound})",
                o.specific_impulse_s
            );
        }
    }
}

/// The ejector and the ram (its inlet unstarted) close on the burner's exit choke, where the
/// exit's two roots move as the square root of the choking margin. Evaluated again and again
/// from its own warm state (as the FMU does during initialization and along a step), the
/// engine must give the same thrust: 1e-9 relative, the closure's tolerance (1e-10 of its
/// air-flow bracket) as the choke magnifies it (measured: 5e-10 at worst). Before the exit
/// snapped to the sonic point, the third evaluation at M 3 moved the thrust by 1.3e-6.
#[test]
fn regress_warm_evaluations_agree_at_the_thermal_choke() {
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    let at = |h: f64| arcc::atmosphere::ussa1976(h).unwrap();
    let (sl, a) = (at(0.0), at(17_700.0));
    for (x, phase) in [
        (
            inputs(0.5, sl.pressure_pa, sl.temperature_k),
            OperatingPhase::Ejector,
        ),
        (
            inputs(3.0, a.pressure_pa, a.temperature_k),
            OperatingPhase::Ram,
        ),
    ] {
        let mut warm = Warm::default();
        let first = engine.evaluate(&x, &mut warm).unwrap();
        assert_eq!(
            (first.operating_phase, first.constraint),
            (phase, EjectorConstraint::ExitChoked)
        );
        for k in 1..8 {
            let again = engine.evaluate(&x, &mut warm).unwrap();
            let rel = (again.thrust_axial_n / first.thrust_axial_n - 1.0).abs();
            assert!(
                rel < 1e-9,
                "{phase:?}, evaluation {k}: thrust moved by {rel:e}"
            );
        }
    }
}

/// Along q = 25 kPa from M 1 to 4.5, flown warm in increasing Mach as an ascent would, the
/// thrust never falls by more than 1 % from one 0.1 Mach step to the next (in scram it falls
/// by 0.3-0.4 % a step as the capture per unit q falls). Until 2026-12-15 two closures landed
/// on a jump of their residual, where the air chokes beside the plume (the Fabri limit): the
/// ejector reported `PressureMatch` with a subsonic exit at up to 35 times p∞ left unexpanded
/// (thrust −9.5 % at M 1.2), and the ram a thermal choke that was not one (−24 % at M 2.6).
#[test]
fn regress_q_25_kpa_has_no_thrust_drops_from_jump_roots() {
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    let mut warm = Warm::default();
    let mut prev: Option<(f64, f64)> = None;
    for i in 10..=45 {
        let mach = 0.1 * f64::from(i);
        let h = arcc::atmosphere::altitude_for_dynamic_pressure(mach, 25_000.0).unwrap();
        let x = ArccInputs::full_throttle_at(mach, h, 0.0).unwrap();
        let o = engine.evaluate(&x, &mut warm).unwrap();
        assert_ne!(o.constraint, EjectorConstraint::PressureMatch, "M {mach}");
        if let Some((m, f)) = prev {
            assert!(
                o.thrust_axial_n > 0.99 * f,
                "M {m:.1} → {mach:.1} ({:?}, {:?}): thrust {f} → {}",
                o.operating_phase,
                o.constraint,
                o.thrust_axial_n
            );
        }
        prev = Some((mach, o.thrust_axial_n));
    }
}

/// The ram's isolator, the duct's constant area ahead of the struts: a shock train that
/// leaves the started capture subsonic across the whole area ends in its normal-shock state
/// (`StartedInlet::normal_shock`), with the capture's ṁ, I = pA + ṁV and H to 1e-9 (the
/// control volume's root on V, 1e-12 of its bracket, and its temperature Newton), and its
/// total pressure within 2 % of the calorically perfect closed form (NACA 1135 eq. 99, γ 1.4)
/// at M 2–3.5: the air behind the shock is at 400-800 K, where its γ is 1.37-1.40. The
/// duct at that total pressure recovers the same state at station 1 (1e-9). Until 2026-12-15
/// the ram's unknown was the air's total pressure up to the ramp shock's: at M 2.8-4.5 on
/// q = 50 kPa a subsonic state whose stream thrust exceeded the captured flow's by 0.1-2.1 MN,
/// with no wall to push it.
#[test]
fn val_ram_isolator_is_the_normal_shock() {
    use arcc::engine::arcc::gas::{at_area, Branch};
    let p = ArccParams::DEFAULT;
    let a1 = p.duct_area_m2();
    for (mach, alpha_deg) in [(2.0, 0.0), (3.0, 0.0), (3.5, 5.0)] {
        let h = arcc::atmosphere::altitude_for_dynamic_pressure(mach, 50_000.0).unwrap();
        let atm = arcc::atmosphere::ussa1976(h).unwrap();
        let fs = inlet::FreeStream {
            mach,
            p_pa: atm.pressure_pa,
            t_k: atm.temperature_k,
            alpha_rad: f64::to_radians(alpha_deg),
        };
        let inl = inlet::inlet(&p, &fs, inlet::air()).unwrap();
        let s = inl.started.unwrap();
        let ns = s.normal_shock(a1).unwrap();
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(
            ns.mach() < 1.0,
            "M {mach}: M behind the shock {}",
            ns.mach()
        );
        assert!(rel(ns.mass_flow_kg_s, s.flow.mass_flow_kg_s) < 1e-12);
        assert!(
            rel(ns.impulse_n(a1), s.flow.impulse_n(a1)) < 1e-9,
            "M {mach}: I"
        );
        assert!(
            rel(ns.total_enthalpy_j_kg(), s.flow.total_enthalpy_j_kg()) < 1e-9,
            "M {mach}: H"
        );
        let p0_ns = ns.stagnation().unwrap().1;
        let closed_form = arcc::gasdynamics::normal_shock(s.flow.mach(), 1.4).unwrap();
        assert!(
            rel(p0_ns / s.p0_pa, closed_form.p02_p01) < 2e-2,
            "M {mach}: p02/p01 {} against {}",
            p0_ns / s.p0_pa,
            closed_form.p02_p01
        );
        let back = at_area(
            s.flow.gas,
            inl.t0_k,
            p0_ns,
            s.flow.mass_flow_kg_s,
            a1,
            Branch::Subsonic,
        )
        .unwrap();
        assert!(
            rel(back.impulse_n(a1), s.flow.impulse_n(a1)) < 1e-9,
            "M {mach}: station 1"
        );
    }
}
