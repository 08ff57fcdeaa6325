//! The ARCC burner 4 → 5 marched along x (`engine::arcc::burner`): the march against the finite
//! control volume, its own balances, the transpiration coolant's size, and thermal choking
//! inside the burner as a value. Run: `cargo test --release --test engine_arcc_burner_val`.

use arcc::engine::arcc::burner::{self, march_with};
use arcc::engine::arcc::control_volume::frozen_exit;
use arcc::engine::arcc::gas::{Branch, Flow, Gas};
use arcc::engine::arcc::{inlet, ArccInputs, Warm};
use arcc::engine::{ArccEngine, ArccParams};
use arcc::thermo::{equilibrium_hp, ElementBudget};

fn hydrogen() -> Gas {
    let mut h2 = [0.0; arcc::thermo::data::N_SPECIES];
    h2[arcc::thermo::species::species_index("H2").unwrap()] = 1.0 / 2.015_88e-3;
    Gas::new(h2)
}

/// A head stream of air and hydrogen at equivalence ratio `phi`, T 1000 K, p 1 bar, Mach
/// `mach`, filling the default duct; and its products (equilibrium at the head's static h, p).
fn head(phi: f64, mach: f64) -> (Flow, Gas, f64) {
    let p = ArccParams::DEFAULT;
    let area = p.duct_area_m2();
    let u = Gas::blend(
        &inlet::air(),
        1.0,
        &hydrogen(),
        phi * arcc::engine::arcc::duct::STOICHIOMETRIC_H2_AIR,
    );
    let props = u.at(1000.0, 1e5);
    let v = mach * props.speed_of_sound_m_s;
    let flow = Flow {
        gas: u,
        t_k: 1000.0,
        p_pa: 1e5,
        v_m_s: v,
        mass_flow_kg_s: props.density_kg_m3 * v * area,
    };
    let el = ElementBudget::from_moles_per_kg(u.moles_per_kg());
    let b = equilibrium_hp(&el, props.enthalpy_j_kg, 1e5, None).unwrap();
    (flow, Gas::new(b.moles_per_kg), area)
}

/// Heat release alone (no friction, wall heat or coolant): the march's exit is the frozen
/// control volume's on the products (ṁ, I, H of the head; Rayleigh flow is path-independent),
/// subsonic and supersonic. Tolerance 1e-8 relative: the march here runs at 1e-10 per step on
/// each logarithm, over some tens of steps; the control volume's root is 1e-13.
#[test]
fn val_burner_march_with_heat_only_is_the_control_volume() {
    let p = ArccParams::DEFAULT;
    for (phi, mach, branch) in [
        (0.4, 0.3, Branch::Subsonic),
        (0.3, 2.5, Branch::Supersonic),
        (0.4, 4.0, Branch::Supersonic),
    ] {
        let (h, b, area) = head(phi, mach);
        let m = march_with(&p, &h, &b, &hydrogen(), area, false, 1e-10).unwrap();
        assert!(m.coolant_kg_s.abs() < 1e-9 * h.mass_flow_kg_s && m.friction_n.abs() < 1e-3);
        let cv = frozen_exit(
            &b,
            h.mass_flow_kg_s,
            h.impulse_n(area),
            h.total_enthalpy_j_kg(),
            area,
            branch,
            h.t_k,
        )
        .unwrap()
        .flow;
        let rel = |x: f64, y: f64| (x / y - 1.0).abs();
        eprintln!(
            "phi {phi} M {mach}: march T {:.3} p {:.1} V {:.3}, CV T {:.3} p {:.1} V {:.3}",
            m.exit.t_k, m.exit.p_pa, m.exit_v_m_s, cv.t_k, cv.p_pa, cv.v_m_s
        );
        for (a, c, what) in [
            (m.exit.t_k, cv.t_k, "T"),
            (m.exit.p_pa, cv.p_pa, "p"),
            (m.exit_v_m_s, cv.v_m_s, "V"),
        ] {
            assert!(rel(a, c) < 1e-8, "phi {phi} M {mach}: {what} {a} vs {c}");
        }
    }
}

/// The march with its wall: momentum I_head − I_exit is the friction (by construction), and
/// its energy balance closes on the coolant at the supply enthalpy (the wall heat returns with
/// it). Tolerance 1e-5 of the enthalpy flux scale ṁ·1 MJ/kg: the engine's march accuracy
/// `burner::REL_TOL` = 1e-7 per step on T and V, over tens of steps. The wall heat
/// is ṁ_c (h_H2(T_w) − h_H2(T_s)) exactly.
#[test]
fn prop_burner_march_balances_energy_with_wall_heat_and_coolant() {
    let p = ArccParams::DEFAULT;
    let h2 = hydrogen();
    let h_s = h2.at(burner::COOLANT_SUPPLY_T_K, 1e5).enthalpy_j_kg;
    let h_w = h2.at(p.wall_temperature_k, 1e5).enthalpy_j_kg;
    for (phi, mach) in [(0.4, 0.3), (0.3, 2.5)] {
        let (h, b, area) = head(phi, mach);
        let m = burner::march(&p, &h, &b, &h2, area).unwrap();
        assert!(m.coolant_kg_s > 0.0 && m.friction_n > 0.0 && m.wall_heat_w > 0.0);
        let e_in = h.mass_flow_kg_s * h.total_enthalpy_j_kg() + m.coolant_kg_s * h_s;
        let e_out = (h.mass_flow_kg_s + m.coolant_kg_s) * m.exit_total_enthalpy_j_kg;
        let scale = h.mass_flow_kg_s * 1e6;
        assert!(
            (e_out - e_in).abs() < 1e-5 * scale,
            "phi {phi} M {mach}: energy {e_out} vs {e_in}"
        );
        assert!((m.wall_heat_w - m.coolant_kg_s * (h_w - h_s)).abs() <= 1e-12 * m.wall_heat_w);
        eprintln!(
            "phi {phi} M {mach}: coolant {:.3} kg/s ({:.3} %), wall heat {:.1} MW, friction {:.0} N",
            m.coolant_kg_s,
            100.0 * m.coolant_kg_s / h.mass_flow_kg_s,
            m.wall_heat_w * 1e-6,
            m.friction_n
        );
    }
}

/// Heat beyond what the supersonic head can take (φ 0.8 at M 2.5, 1000 K): the frozen march
/// reaches M = 1 inside the burner, well before its exit, and reports where (the duct's choke
/// is then the exit control volume's to decide, in equilibrium), with its wall integrals
/// extrapolated to the full length: finite and of the sign they have, not a NaN or a panic.
/// Its profile beyond the choke holds the sonic state.
#[test]
fn val_thermal_choking_inside_the_burner_is_reported() {
    let p = ArccParams::DEFAULT;
    let (h, b, area) = head(0.8, 2.5);
    let m = march_with(&p, &h, &b, &hydrogen(), area, true, burner::REL_TOL).unwrap();
    let x = m.choked_at_m.expect("must choke inside the burner");
    let x_l = x / p.combustor_length_m;
    eprintln!(
        "chokes at x/L = {x_l:.3}; friction {:.0} N, coolant {:.3} kg/s",
        m.friction_n, m.coolant_kg_s
    );
    assert!(x_l > 0.1 && x_l < 0.9, "x/L {x_l}");
    assert!(m.friction_n.is_finite() && m.friction_n > 0.0);
    assert!(m.coolant_kg_s.is_finite() && m.coolant_kg_s > 0.0);
    let last = m.profile[m.profile.len() - 1];
    assert!(
        (last.mach - 1.0).abs() < 1e-6 && (last.x_m - x).abs() < 1e-9,
        "{last:?}"
    );
}

/// The transpiration coolant sized by the wall heat it absorbs, at sea-level static and at
/// M 6 on q = 50 kPa: a physically sized share of the burner's flow (0.1–2 %: the H2 heated
/// from 300 K to the 1000 K wall absorbs about 10 MJ/kg against a wall heat flux of order
/// 1 MW/m²), well under the 3 % the fixed blowing ratio F = 0.001 gave at sea level.
#[test]
fn val_coolant_follows_the_wall_heat() {
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    let h6 = arcc::atmosphere::altitude_for_dynamic_pressure(6.0, 50_000.0).unwrap();
    for (mach, h) in [(0.0, 0.0), (6.0, h6)] {
        let atm = arcc::atmosphere::ussa1976(h).unwrap();
        let x = ArccInputs {
            mach,
            ambient_pressure_pa: atm.pressure_pa,
            ambient_temperature_k: atm.temperature_k,
            alpha_rad: 0.0,
            throttle: 1.0,
            mixture_ratio: 6.0,
            duct_equivalence_ratio: 1.0,
        };
        let o = engine.evaluate(&x, &mut Warm::default()).unwrap();
        let b = &o.burner;
        let wall_area = 2.0 * (12.0 + 1.5) * ArccParams::DEFAULT.combustor_length_m;
        eprintln!(
            "M {mach} ({:?}): coolant {:.2} kg/s = {:.3} % of the exit flow, wall heat {:.1} MW \
             ({:.2} MW/m2), frozen - equilibrium exit T {:+.4} p {:+.4} V {:+.4}",
            o.operating_phase,
            b.coolant_kg_s,
            100.0 * b.coolant_fraction,
            b.wall_heat_w * 1e-6,
            b.wall_heat_w * 1e-6 / wall_area,
            b.frozen_minus_equilibrium[0],
            b.frozen_minus_equilibrium[1],
            b.frozen_minus_equilibrium[2],
        );
        assert!(
            b.coolant_fraction > 1e-3 && b.coolant_fraction < 0.02,
            "M {mach}: coolant fraction {}",
            b.coolant_fraction
        );
        assert!(b.profile.iter().all(|pt| pt.p_pa > 0.0 && pt.t_k > 0.0));
    }
}
