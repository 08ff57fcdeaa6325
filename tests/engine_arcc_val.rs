//! The ARCC engine core (`arcc::engine::arcc`) against outside truth: the capture of eq. 2.3.4
//! against an oblique-shock continuity computed here from NACA 1135, the vacuum limit against
//! the thermochemistry core's rocket with the same total expansion, sea-level static
//! operation, and finite outputs over the envelope.

use arcc::engine::arcc::{inlet, ArccInputs, EjectorConstraint, Warm};
use arcc::engine::{ArccEngine, ArccParams, OperatingPhase};
use arcc::thermo::{rocket_performance, RocketInput};

#[path = "common/arcc_inputs.rs"]
mod arcc_inputs;
#[path = "common/shock.rs"]
mod shock;
use arcc_inputs::inputs;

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
