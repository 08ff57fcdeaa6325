//! No force counted twice: the engine's and the aerodynamics' forces on the underbody add up to
//! one control-volume momentum balance (docs/interfaces.md, "Force bookkeeping").
//!
//! The control volume is the stream tube that the engine swallows, from the free stream to the
//! end of the external nozzle ramp, in the plane of the engine's two-dimensional inlet
//! (width b, ramp length L along the surface, duct height h). Its walls are the forebody ramp
//! ahead of the lip (the aerodynamics' surface), the duct with its struts and the nozzle ramp
//! (the engine's). Its free boundaries are the dividing streamline ahead of the lip, at p∞
//! ahead of the ramp shock and at the post-shock pressure p1 over the length ℓ = L − h
//! cot(σ − δ) between the shock and the lip, and the jet's lower boundary, which in the
//! engine's one-dimensional nozzle (A = A5 + b x tan θ) runs along the duct axis and carries no
//! axial force. With gauge pressures, the axial force (forward positive) of all its walls on the
//! vehicle is then the momentum balance
//!
//!   T_cv = [ṁ_e V_e + (p_e − p∞) A_e] − ṁ V∞ cos α − (p1 − p∞) b ℓ sin δb,
//!
//! and the normal force (up) of the walls from the free stream to the duct axis is
//!
//!   N_cv = ṁ V∞ sin α + (p1 − p∞) b ℓ cos δb.
//!
//! Nothing here uses the walls' pressures: only the free stream, the capture ṁ, the exit state
//! e, and the ramp shock (σ and p1 solved in this test from the θ–β–M relation, NACA 1135 eqs.
//! 128 and 139). The same walls as the two FMUs count them: the engine's `thrust_axial_n` (the
//! walls from station 1 to e, the shoulder's turning included) plus the forebody ramp's
//! pressure on the tube's ramp (b L, which is the aerodynamics' ramp band) plus whatever the
//! aerodynamics counts on the nozzle band that the jet covers. The two must agree. Both fail
//! if a surface is counted twice or not at all: the aerodynamics' free-stream pressure on the
//! jet-covered nozzle band, counted by both before 2026-12-15, is 0.4–1.2 % of the thrust (25–80
//! kN of drag at M 10–6) and a download; the station-1 stream thrust taken along the duct axis
//! instead of the ramp (the shoulder's turning counted by neither) is 0.3–0.4 % of it axially
//! and 0.4 MN of normal force.

use arcc::aero::{Aerodynamics, FlightCondition, Vehicle};
use arcc::atmosphere::altitude_for_dynamic_pressure;
use arcc::engine::arcc::{inlet, ArccInputs, Warm};
use arcc::engine::{ArccEngine, ArccParams, OperatingPhase};

#[path = "common/shock.rs"]
mod shock;
use shock::weak_shock_angle;

/// One flight state, both FMUs' cores, and the balance.
struct Balance {
    /// The momentum balance's axial and normal force (N).
    t_cv: f64,
    n_cv: f64,
    /// What the two FMUs count on the same walls, the ramp at the pressure behind the shock
    /// solved here (N).
    t_fmus: f64,
    n_fmus: f64,
    /// The same with the aerodynamics' own force on its ramp band (N), and the ramp force at p1.
    t_fmus_aero_ramp: f64,
    n_fmus_aero_ramp: f64,
    t_ramp: f64,
    n_ramp: f64,
    /// The ramp pressure behind the shock solved here and the aerodynamics' (Pa).
    p1_pa: f64,
    p_ramp_aero_pa: f64,
    /// The aerodynamics' force on the jet-covered nozzle band with and without the jet (N, axial).
    nozzle_axial_with_jet: f64,
    nozzle_axial_unpowered: f64,
    /// The shoulder's share of the thrust, I1 (1 − cos δb) (N).
    shoulder_axial: f64,
    /// Scale of the balance: the exit stream thrust (N).
    scale: f64,
    thrust: f64,
    /// The aerodynamics' own ramp band against the tube's ramp (m², surface).
    ramp_band_m2: f64,
    tube_ramp_m2: f64,
}

fn balance(mach: f64, q_pa: f64, alpha_deg: f64) -> Balance {
    let p = ArccParams::DEFAULT;
    let alpha = alpha_deg.to_radians();
    let h = altitude_for_dynamic_pressure(mach, q_pa).unwrap();
    let x = ArccInputs::full_throttle_at(mach, h, alpha).unwrap();
    let (p_inf, t_inf) = (x.ambient_pressure_pa, x.ambient_temperature_k);
    let engine = ArccEngine::new(p).unwrap();
    let out = engine.evaluate(&x, &mut Warm::default()).unwrap();
    assert_eq!(
        out.operating_phase,
        OperatingPhase::Scram,
        "M {mach}: the balance is written for the started inlet"
    );
    // The free stream as the engine flies it (its speed of sound is the frozen air's).
    let fs = inlet::FreeStream {
        mach,
        p_pa: p_inf,
        t_k: t_inf,
        alpha_rad: alpha,
    };
    let v_inf = inlet::inlet(&p, &fs, inlet::air()).unwrap().free.v_m_s;
    // The ramp shock, solved here in the free stream's own γ (the engine's frozen air).
    let g = inlet::air().at(t_inf, p_inf).gamma;
    let db = p.ramp_angle_rad;
    let delta = db + alpha;
    let sigma = weak_shock_angle(mach, delta, g);
    let mn = mach * sigma.sin();
    let p1 = p_inf * (1.0 + 2.0 * g / (g + 1.0) * (mn * mn - 1.0));
    let (b, l, hd) = (p.capture_width_m, p.ramp_length_m, p.capture_height_m);
    let ell = l - hd / (sigma - delta).tan();
    assert!(
        ell > 0.0,
        "M {mach}: the shock must stand ahead of the lip for the uniform station 1"
    );
    let mdot = out.air_flow_kg_s;
    let e = &out.stations[7];
    assert_eq!(e.name, "e");
    let ie = e.mass_flow_kg_s * e.v_m_s + (e.p_pa - p_inf) * e.area_m2;
    let t_cv = ie - mdot * v_inf * alpha.cos() - (p1 - p_inf) * b * ell * db.sin();
    let n_cv = mdot * v_inf * alpha.sin() + (p1 - p_inf) * b * ell * db.cos();
    // The aerodynamics, with the engine's jet at the nozzle (as the ascent connects them).
    let aero = Aerodynamics::new(Vehicle::default()).unwrap();
    let cond = |ratio: f64, m_e: f64| FlightCondition {
        nozzle_exit_pressure_ratio: ratio,
        nozzle_exit_mach: m_e,
        ..FlightCondition::unpowered(mach, alpha, 0.0, t_inf, 1e8)
    };
    let powered = aero
        .panel_loads(&cond(out.nozzle_exit_pressure_ratio, out.nozzle_exit_mach))
        .unwrap();
    let unpowered = aero.panel_loads(&cond(0.0, 0.0)).unwrap();
    let q = 0.5 * 1.4 * p_inf * mach * mach;
    let qs = q * aero.vehicle().reference_area_m2;
    let p_ramp = p_inf + powered.cp_ramp * q;
    let ramp = |pr: f64| {
        (
            -(pr - p_inf) * b * l * db.sin(),
            (pr - p_inf) * b * l * db.cos(),
        )
    };
    let (t_ramp, n_ramp) = ramp(p1);
    // The aerodynamics' own force on its ramp band (the same surface: the band is the inlet ramp).
    let (t_ramp_aero, n_ramp_aero) = (-powered.ramp.ca * qs, powered.ramp.cn * qs);
    let nozzle_axial = |loads: &arcc::aero::panels::PanelLoads| -loads.nozzle.ca * qs;
    let s1 = &out.stations[0];
    let i1 = s1.mass_flow_kg_s * s1.v_m_s + (s1.p_pa - p_inf) * s1.area_m2;
    let v = aero.vehicle();
    Balance {
        t_cv,
        n_cv,
        t_fmus: out.thrust_axial_n + t_ramp + nozzle_axial(&powered),
        n_fmus: out.inlet_turning_normal_n + n_ramp,
        t_fmus_aero_ramp: out.thrust_axial_n + t_ramp_aero + nozzle_axial(&powered),
        n_fmus_aero_ramp: out.inlet_turning_normal_n + n_ramp_aero,
        t_ramp,
        n_ramp,
        p1_pa: p1,
        p_ramp_aero_pa: p_ramp,
        nozzle_axial_with_jet: nozzle_axial(&powered),
        nozzle_axial_unpowered: nozzle_axial(&unpowered),
        shoulder_axial: i1 * (1.0 - db.cos()),
        scale: ie.abs(),
        thrust: out.thrust_axial_n,
        ramp_band_m2: v.ramp_area_fraction * v.reference_area_m2 / v.ramp_angle_rad.cos(),
        tube_ramp_m2: b * l,
    }
}

/// Three scram states of the ascent's corridor. With the ramp at the pressure behind the shock
/// solved here, tolerance 1e-9 of the exit stream thrust: the balance is exact for the
/// engine's uniform station 1, and its inputs are closed forms (the engine's shock angle solved
/// to 1e-12, this test's by bisection). The discriminating terms are 10⁴ times larger or more,
/// and the test checks that too. The aerodynamics' own ramp pressure is that of a calorically
/// perfect γ = 1.4 air, the engine's that of the frozen NASA-polynomial air (γ 1.4005–1.4015
/// at 220–230 K, and its speed of sound from it): they agree within 0.5 % (the bound; 0.32 %
/// to 0.37 % measured at M 6–10). So the two FMUs' own forces, the aerodynamics' on its whole
/// ramp band (which is the tube's ramp), meet the balance within 0.5 % of the ramp's force.
#[test]
fn val_no_force_counted_twice_around_the_underbody() {
    for &(mach, q_pa, alpha_deg) in &[(6.0, 50e3, 3.0), (8.0, 50e3, 2.0), (10.0, 40e3, 4.0)] {
        let r = balance(mach, q_pa, alpha_deg);
        let tol = 1e-9 * r.scale;
        println!(
            "M {mach}, q {q_pa} Pa, α {alpha_deg}°: axial {:.1} N (momentum) vs {:.1} N (FMUs), \
             normal {:.1} vs {:.1} N; thrust {:.0} N; the aerodynamics' free-stream pressure on \
             the nozzle band {:.0} N axial unpowered, {:.3} N under the jet; shoulder {:.0} N; \
             ramp band {:.0} m² vs the tube's ramp {:.0} m²",
            r.t_cv,
            r.t_fmus,
            r.n_cv,
            r.n_fmus,
            r.thrust,
            r.nozzle_axial_unpowered,
            r.nozzle_axial_with_jet,
            r.shoulder_axial,
            r.ramp_band_m2,
            r.tube_ramp_m2
        );
        assert!(
            (r.t_cv - r.t_fmus).abs() < tol,
            "M {mach}: axial {} vs {}",
            r.t_cv,
            r.t_fmus
        );
        assert!(
            (r.n_cv - r.n_fmus).abs() < tol,
            "M {mach}: normal {} vs {}",
            r.n_cv,
            r.n_fmus
        );
        // The balance would see either old booking.
        assert!(r.nozzle_axial_unpowered.abs() > 1e4 * tol, "M {mach}");
        assert!(r.shoulder_axial > 1e4 * tol, "M {mach}");
        assert!(r.nozzle_axial_with_jet == 0.0, "M {mach}");
        let dp = r.p_ramp_aero_pa / r.p1_pa - 1.0;
        println!(
            "  with the aerodynamics' ramp pressure ({:+.2e} of p1): axial {:.1} N, normal {:.1} N \
             against the momentum balance",
            dp,
            r.t_fmus_aero_ramp - r.t_cv,
            r.n_fmus_aero_ramp - r.n_cv
        );
        assert!(dp.abs() < 5e-3, "M {mach}: ramp pressure {dp:e}");
        // The band and the tube's ramp are one surface (to the four digits of the fraction).
        assert!(
            (r.ramp_band_m2 / r.tube_ramp_m2 - 1.0).abs() < 1e-4,
            "M {mach}"
        );
        let near = |fmus: f64, cv: f64, ramp: f64| (fmus - cv).abs() < 5e-3 * ramp.abs();
        assert!(
            near(r.t_fmus_aero_ramp, r.t_cv, r.t_ramp),
            "M {mach}: axial"
        );
        assert!(
            near(r.n_fmus_aero_ramp, r.n_cv, r.n_ramp),
            "M {mach}: normal"
        );
    }
}

/// With the engine off the nozzle band is the aerodynamics' again: its free-stream pressure is
/// counted in full (no jet, nothing for the engine to count). Exact: the same panel function.
#[test]
fn prop_the_unpowered_nozzle_band_carries_the_free_stream() {
    let aero = Aerodynamics::new(Vehicle::default()).unwrap();
    let loads = aero
        .panel_loads(&FlightCondition::unpowered(8.0, 0.05, 0.0, 230.0, 1e8))
        .unwrap();
    assert_eq!(loads.nozzle_open, 1.0);
    let v = aero.vehicle();
    assert_eq!(loads.nozzle.cn, v.nozzle_area_fraction * loads.cp_nozzle);
    let c = aero
        .evaluate(&FlightCondition::unpowered(8.0, 0.05, 0.0, 230.0, 1e8))
        .unwrap();
    let (cn, _, _) = loads.total();
    assert!((c.cn - cn).abs() < 1e-15, "{} vs {cn}", c.cn);
}
