//! The ARCC engine evaluated warm, as the FMU steps it: the same thrust again and again at the
//! thermal choke, and no jumps along a line of constant q flown in increasing Mach.

use arcc::engine::arcc::{inlet, ArccInputs, EjectorConstraint, Warm};
use arcc::engine::{ArccEngine, ArccParams, OperatingPhase};

#[path = "common/arcc_inputs.rs"]
mod arcc_inputs;
use arcc_inputs::inputs;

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
