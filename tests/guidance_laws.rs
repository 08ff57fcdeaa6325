//! The atmospheric laws' limits and schedules, checked as contracts: the angle-of-attack range
//! from the whole normal force, and the Mach schedule of the constant-q target.

use arcc::constants::G0_M_S2;
use arcc::guidance::laws::{alpha_range_rad, q_target_pa, AirState};
use arcc::guidance::GuidanceParams;

fn state(q_pa: f64, thrust_normal_n: f64) -> AirState {
    AirState {
        speed_m_s: 900.0,
        gamma_rad: 0.3,
        q_pa,
        mass_kg: 250e3,
        thrust_n: 6e6,
        thrust_normal_n,
        altitude_m: 15e3,
    }
}

#[test]
fn prop_alpha_range_keeps_lift_plus_engine_normal_force_within_the_load_factor() {
    let p = GuidanceParams::DEFAULT;
    for &fn_n in &[0.0, 2e6, 6e6, -3e6] {
        for &q in &[5e3, 30e3, 60e3] {
            let s = state(q, fn_n);
            let (lo, hi) = alpha_range_rad(&p, &s);
            assert!(lo <= hi, "q {q}, F_n {fn_n}: {lo} > {hi}");
            assert!(lo >= -p.max_alpha_rad - 1e-12 && hi <= p.max_alpha_rad + 1e-12);
            let limit = p.max_normal_load_factor * s.mass_kg * G0_M_S2;
            for a in [lo, hi] {
                let total = q * p.lift_slope_area_m2_rad * a + fn_n;
                // 1e-6 relative: the bound is computed in one division.
                assert!(
                    total.abs() <= limit * (1.0 + 1e-6),
                    "q {q}, F_n {fn_n}, α {a}: {total}"
                );
            }
        }
    }
}

#[test]
fn prop_alpha_range_is_symmetric_without_an_engine_normal_force() {
    // A pure rocket (F_n = 0) keeps the former ±limit.
    let p = GuidanceParams::DEFAULT;
    let (lo, hi) = alpha_range_rad(&p, &state(50e3, 0.0));
    assert_eq!(lo, -hi);
}

#[test]
fn prop_alpha_range_allows_a_nose_down_alpha_that_cancels_an_upward_ramp_force() {
    // With the ramp pushing up 2 times the weight at q = 50 kPa a limit on the lift alone gave
    // |α| ≤ 5.3°; counting the sum, α reaches −9.5° (4.5 g of downward lift: the 2.5 g limit
    // plus the ramp's 2 g) and at most +2.1° (0.5 g).
    let p = GuidanceParams::DEFAULT;
    let s = state(50e3, 2.0 * 250e3 * G0_M_S2);
    let (lo, hi) = alpha_range_rad(&p, &s);
    let per_rad = 50e3 * p.lift_slope_area_m2_rad;
    let w = 250e3 * G0_M_S2;
    assert!((lo - (-4.5 * w / per_rad).max(-p.max_alpha_rad)).abs() < 1e-12);
    assert!((hi - 0.5 * w / per_rad).abs() < 1e-12);
}

#[test]
fn prop_q_target_follows_its_mach_schedule_continuously() {
    let p = GuidanceParams {
        transonic_dynamic_pressure_pa: 35e3,
        ..GuidanceParams::DEFAULT
    };
    assert_eq!(q_target_pa(&p, 0.5), (35e3, 0.0));
    assert_eq!(q_target_pa(&p, p.transonic_end_mach).0, 35e3);
    assert_eq!(
        q_target_pa(&p, p.climb_q_mach).0,
        p.climb_dynamic_pressure_pa
    );
    assert_eq!(q_target_pa(&p, 6.0), (p.climb_dynamic_pressure_pa, 0.0));
    let mid = 0.5 * (p.transonic_end_mach + p.climb_q_mach);
    let (q, slope) = q_target_pa(&p, mid);
    // Linear in Mach: the midpoint value and the constant slope (1e-9: round-off only).
    assert!((q - 0.5 * (35e3 + p.climb_dynamic_pressure_pa)).abs() < 1e-9);
    let expect = (p.climb_dynamic_pressure_pa - 35e3) / (p.climb_q_mach - p.transonic_end_mach);
    assert!((slope - expect).abs() < 1e-9);
}

#[test]
fn prop_q_target_defaults_hold_one_dynamic_pressure() {
    let p = GuidanceParams::DEFAULT;
    for m in [0.0, 1.0, 1.5, 3.0, 10.0] {
        assert_eq!(q_target_pa(&p, m).0, p.climb_dynamic_pressure_pa);
    }
}
