//! The duct integrator (`gasdynamics::duct`) driven by one independent variable at a time,
//! against Shapiro's closed forms (1953, chs. 4, 6, 7 and 8): isentropic area change, Fanno
//! friction, Rayleigh heating and constant-area mass addition. Each reference is the closed
//! form written here and inverted by bisection, without calling the code under test.
//!
//! Tolerance 1e-6 relative (the ARCC engine issue's figure): the integrator keeps each
//! logarithm's error below 1e-10 per step, and these ducts take tens of steps, so the global
//! error is about 1e-9; the choking point x* is located to the same order, because near M = 1
//! the integration runs in M² (the module doc), where x(M²) is smooth.

use arcc::gasdynamics::duct::{integrate_duct, DuctEnd, DuctState};
use arcc::gasdynamics::Drivers;

const G: f64 = 1.4;
const W_AIR: f64 = 0.028_964_4;
const REL_TOL: f64 = 1e-10;
const TOL: f64 = 1e-6;

fn start(mach: f64) -> DuctState {
    DuctState::new(0.0, mach, 1e5, 300.0, 0.01, G, W_AIR)
}

fn psi(m: f64) -> f64 {
    1.0 + 0.5 * (G - 1.0) * m * m
}

/// Root of `f(M) = target` on [lo, hi] by bisection, f monotone.
fn bisect(f: impl Fn(f64) -> f64, target: f64, mut lo: f64, mut hi: f64) -> f64 {
    let rising = f(hi) > f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) < target) == rising {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn exit(end: DuctEnd) -> DuctState {
    match end {
        DuctEnd::Exit(s) => s,
        DuctEnd::Choked { x_m, .. } => panic!("choked at {x_m}"),
    }
}

fn choked(end: DuctEnd) -> (f64, DuctState) {
    match end {
        DuctEnd::Choked { x_m, state } => {
            assert!((state.mach - 1.0).abs() < 1e-12);
            (x_m, state)
        }
        DuctEnd::Exit(s) => panic!("reached the exit at M {}", s.mach),
    }
}

#[test]
fn val_isentropic_area_change_shapiro_ch4() {
    // A/A* = (1/M)(2ψ/(γ+1))^((γ+1)/(2(γ−1))) with A = A0 exp(kx), and p0 constant.
    let area_ratio = |m: f64| (2.0 * psi(m) / (G + 1.0)).powf(3.0) / m;
    let p0p = |m: f64| psi(m).powf(3.5);
    let k = 0.1;
    for (m0, rate, sup) in [
        (0.3, -k, false),
        (1.5, k, true),
        (0.6, k, false),
        (2.5, -k, true),
    ] {
        let mut model = |_: &DuctState| Drivers {
            area: rate,
            ..Drivers::default()
        };
        let s = exit(integrate_duct(start(m0), 2.0, &mut model, REL_TOL).unwrap());
        let target = area_ratio(m0) * (2.0 * rate).exp();
        let m = if sup {
            bisect(area_ratio, target, 1.0, 50.0)
        } else {
            bisect(area_ratio, target, 1e-6, 1.0)
        };
        assert!(rel(s.mach, m) < TOL, "M0 {m0}: {} vs {m}", s.mach);
        assert!(rel(s.p_pa, 1e5 * p0p(m0) / p0p(m)) < TOL);
        assert!(rel(s.area_m2, 0.01 * (2.0 * rate).exp()) < 1e-12);
    }
    // Converging ducts choke where A = A*: x* = ln(A0/A*)/k.
    for m0 in [0.3, 2.5] {
        let mut model = |_: &DuctState| Drivers {
            area: -k,
            ..Drivers::default()
        };
        let (x, s) = choked(integrate_duct(start(m0), 100.0, &mut model, REL_TOL).unwrap());
        let x_star = area_ratio(m0).ln() / k;
        assert!(rel(x, x_star) < TOL, "M0 {m0}: {x} vs {x_star}");
        assert!(rel(s.p_pa, 1e5 * p0p(m0) / p0p(1.0)) < TOL);
    }
}

#[test]
fn val_subsonic_venturi_passes_its_throat_near_sonic() {
    // A(x) = A_t (1 + k (x − 1)²) with A_t/A* = 1.005: M ≈ 0.93 at the throat, inside the
    // sonic band, where the drivers turn from toward M = 1 to away from it. The flow must pass
    // the throat subsonically and leave at the isentropic M of the exit area.
    let area_ratio = |m: f64| (2.0 * psi(m) / (G + 1.0)).powf(3.0) / m;
    let (k, at_astar) = (0.5, 1.005);
    let a0 = at_astar * (1.0 + k);
    let m0 = bisect(area_ratio, a0, 1e-6, 1.0);
    let mut model = |s: &DuctState| {
        let u = s.x_m - 1.0;
        Drivers {
            area: 2.0 * k * u / (1.0 + k * u * u),
            ..Drivers::default()
        }
    };
    let s = exit(integrate_duct(start(m0), 2.0, &mut model, REL_TOL).unwrap());
    assert!(rel(s.mach, m0) < TOL, "{} vs {m0}", s.mach);
}

#[test]
fn val_fanno_friction_shapiro_ch6() {
    // 4fL*/D = (1−M²)/(γM²) + ((γ+1)/(2γ)) ln((γ+1)M²/(2ψ)); p/p* = sqrt((γ+1)/(2ψ))/M.
    let flmax = |m: f64| {
        (1.0 - m * m) / (G * m * m)
            + (G + 1.0) / (2.0 * G) * ((G + 1.0) * m * m / (2.0 * psi(m))).ln()
    };
    let p_pstar = |m: f64| ((G + 1.0) / (2.0 * psi(m))).sqrt() / m;
    let c = 0.02; // 4f/D per metre
    for (m0, sup) in [(0.4, false), (3.0, true)] {
        let mut model = |_: &DuctState| Drivers {
            friction: c,
            ..Drivers::default()
        };
        let l = 0.5 * flmax(m0) / c;
        let s = exit(integrate_duct(start(m0), l, &mut model, REL_TOL).unwrap());
        let target = flmax(m0) - c * l;
        let m = if sup {
            bisect(flmax, target, 1.0, 50.0)
        } else {
            bisect(flmax, target, 1e-3, 1.0)
        };
        assert!(rel(s.mach, m) < TOL, "M0 {m0}: {} vs {m}", s.mach);
        assert!(rel(s.p_pa, 1e5 * p_pstar(m) / p_pstar(m0)) < TOL);
        let (x, _) = choked(integrate_duct(start(m0), 3.0 * l, &mut model, REL_TOL).unwrap());
        assert!(rel(x, flmax(m0) / c) < TOL, "M0 {m0}: x* {x}");
    }
}

#[test]
fn val_rayleigh_heating_shapiro_ch7() {
    // T0/T0* = 2(γ+1)M²ψ/(1+γM²)², p/p* = (1+γ)/(1+γM²); heat = ψ dT0/T0 per metre.
    let t0r = |m: f64| 2.0 * (G + 1.0) * m * m * psi(m) / (1.0 + G * m * m).powi(2);
    let p_pstar = |m: f64| (1.0 + G) / (1.0 + G * m * m);
    let c = 0.05; // dT0/T0 per metre
    for (m0, sup) in [(0.3, false), (2.0, true)] {
        let mut model = |s: &DuctState| Drivers {
            heat: c * psi(s.mach),
            ..Drivers::default()
        };
        let x_star = -t0r(m0).ln() / c;
        let l = 0.5 * x_star;
        let s = exit(integrate_duct(start(m0), l, &mut model, REL_TOL).unwrap());
        let target = t0r(m0) * (c * l).exp();
        let m = if sup {
            bisect(t0r, target, 1.0, 50.0)
        } else {
            bisect(t0r, target, 1e-6, 1.0)
        };
        assert!(rel(s.mach, m) < TOL, "M0 {m0}: {} vs {m}", s.mach);
        assert!(rel(s.p_pa, 1e5 * p_pstar(m) / p_pstar(m0)) < TOL);
        assert!(rel(s.t_k * psi(s.mach), 300.0 * psi(m0) * (c * l).exp()) < TOL);
        let (x, _) = choked(integrate_duct(start(m0), 2.0 * x_star, &mut model, REL_TOL).unwrap());
        assert!(rel(x, x_star) < TOL, "M0 {m0}: x* {x} vs {x_star}");
    }
}

#[test]
fn val_constant_area_mass_addition_shapiro_ch8() {
    // Injected at the stream's T0 with no forward velocity (y = 0): T0 and the impulse
    // pA(1 + γM²) are constant, so ṁ ∝ M sqrt(ψ)/(1 + γM²) (Shapiro §8.5).
    let g_of = |m: f64| m * psi(m).sqrt() / (1.0 + G * m * m);
    let c = 0.03; // dm/m per metre
    for (m0, sup) in [(0.3, false), (2.0, true)] {
        let mut model = |_: &DuctState| Drivers {
            mass: c,
            ..Drivers::default()
        };
        let x_star = (g_of(1.0) / g_of(m0)).ln() / c;
        let l = 0.5 * x_star;
        let s = exit(integrate_duct(start(m0), l, &mut model, REL_TOL).unwrap());
        let target = g_of(m0) * (c * l).exp();
        let m = if sup {
            bisect(g_of, target, 1.0, 50.0)
        } else {
            bisect(g_of, target, 1e-6, 1.0)
        };
        assert!(rel(s.mach, m) < TOL, "M0 {m0}: {} vs {m}", s.mach);
        assert!(rel(s.p_pa * (1.0 + G * m * m), 1e5 * (1.0 + G * m0 * m0)) < TOL);
        assert!(rel(s.t_k * psi(s.mach), 300.0 * psi(m0)) < TOL);
        let m_flow = start(m0).mass_flow_kg_s * (c * l).exp();
        assert!(rel(s.mass_flow_kg_s, m_flow) < 1e-12);
        let (x, _) = choked(integrate_duct(start(m0), 2.0 * x_star, &mut model, REL_TOL).unwrap());
        assert!(rel(x, x_star) < TOL, "M0 {m0}: x* {x} vs {x_star}");
    }
}

#[test]
fn prop_state_stays_consistent_and_sonic_start_is_choked() {
    // V = M sqrt(γRT/W) along a mixed duct (all drivers at once), and M = 1 at the start is
    // choked at once.
    let mut model = |_: &DuctState| Drivers {
        area: 0.02,
        heat: 0.01,
        friction: 0.01,
        mass: 0.005,
        molecular_weight: -0.001,
        gamma: -0.002,
    };
    let s = exit(integrate_duct(start(0.3), 3.0, &mut model, REL_TOL).unwrap());
    let r = arcc::constants::R_UNIVERSAL_J_MOL_K / s.molar_mass_kg_mol;
    assert!(rel(s.v_m_s, s.mach * (s.gamma * r * s.t_k).sqrt()) < 1e-8);
    let (x, _) = choked(integrate_duct(start(1.0), 3.0, &mut model, REL_TOL).unwrap());
    assert_eq!(x, 0.0);
}
