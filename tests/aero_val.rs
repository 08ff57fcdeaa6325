//! The aerodynamics core against theory and published correlations.

use arcc::aero::{friction, hypersonic, subsonic, supersonic};

#[test]
fn val_ackeret_flat_plate_mach_2_alpha_5() {
    // Ackeret linear theory (Anderson, Modern Compressible Flow, 3rd ed., eqs. 9.52–9.53):
    // CL = 4α/β = 0.2015, CD_wave = 4α²/β = 0.01759 at M = 2, α = 5°. The tolerance is half a
    // unit of the last quoted digit.
    let (cl, cd) = supersonic::ackeret_flat_plate(2.0, 5f64.to_radians()).unwrap();
    assert!((cl - 0.2015).abs() < 5e-5, "CL {cl}");
    assert!((cd - 0.01759).abs() < 5e-6, "CD {cd}");
}

#[test]
fn val_delta_with_supersonic_leading_edge_is_ackeret() {
    // Linear theory: a flat delta whose leading edges are supersonic (β tan ε ≥ 1) has the
    // two-dimensional slope 4/β (Brown, NACA Rep. 839); the vehicle's formula must give
    // Ackeret's plate to rounding.
    let alpha = 1e-3;
    for mach in [4.0, 6.0, 10.0] {
        let beta = f64::sqrt(mach * mach - 1.0);
        let (cn_alpha, kv) = supersonic::delta_linear(beta, 0.5, 0.447);
        let (cl, _) = supersonic::ackeret_flat_plate(mach, alpha).unwrap();
        assert!((cn_alpha * alpha - cl).abs() < 1e-12 && kv == 0.0);
    }
}

#[test]
fn val_newtonian_flat_plate_alpha_10() {
    // Newton's sine-squared law, Cp = 2 sin²α on the windward face (Anderson, Hypersonic and
    // High-Temperature Gas Dynamics, 2nd ed., eq. 3.10 with Cp_max = 2): CN = 2 sin²α,
    // CL = CN cos α = 0.05939, CD = CN sin α = 0.01047 at α = 10°. Half a unit of the last digit.
    let (cl, cd) = hypersonic::newtonian_flat_plate(10f64.to_radians(), 2.0).unwrap();
    assert!((cl - 0.05939).abs() < 5e-6, "CL {cl}");
    assert!((cd - 0.01047).abs() < 5e-6, "CD {cd}");
}

#[test]
fn val_prandtl_glauert_mach_0_8() {
    // 1/sqrt(1 − 0.64) = 1/0.6 = 1.6667 (Anderson, Modern Compressible Flow, eq. 9.36).
    let f = subsonic::prandtl_glauert_factor(0.8).unwrap();
    assert!((f - 1.6667).abs() < 5e-5, "{f}");
}

/// The Kármán–Schoenherr mean skin friction of a turbulent flat plate,
/// `0.242/sqrt(Cf) = log10(Re Cf)` (Schoenherr 1932; Hoerner, Fluid-Dynamic Drag, eq. 2-25),
/// solved by bisection: an independent implicit correlation, not the model's explicit fit.
fn karman_schoenherr(re: f64) -> f64 {
    let g = |cf: f64| 0.242 / cf.sqrt() - (re * cf).log10();
    let (mut lo, mut hi) = (1e-4, 2e-2);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn val_turbulent_flat_plate_against_karman_schoenherr() {
    // The model's Prandtl–Schlichting law against the Kármán–Schoenherr correlation from
    // Re = 1e5 to 1e9, the range of the ascent. Tolerance 4 %: Schlichting (Boundary-Layer Theory,
    // ch. 21) presents the explicit law as a fit to Schoenherr's within a few per cent.
    for e in 0..=16 {
        let re = 10f64.powf(5.0 + 0.25 * f64::from(e));
        let ks = karman_schoenherr(re);
        let ps = friction::cf_incompressible(re);
        assert!(
            (ps / ks - 1.0).abs() < 0.04,
            "Re {re:e}: model {ps}, Schoenherr {ks}"
        );
    }
    // Schoenherr's own anchor values (Hoerner, Fluid-Dynamic Drag, fig. 2-5): 0.00293 at 1e7.
    assert!((karman_schoenherr(1e7) - 0.00293).abs() < 2e-5);
}

/// Van Driest II mean skin friction (Van Driest 1956, J. Aero. Sci. 23; transformation
/// functions as tabulated by Hopkins & Inouye, AIAA J. 9, 1971), written here independently
/// with the implicit Kármán–Schoenherr law: `Cf = Cf_KS(Re F_Rx)/F_c`.
fn van_driest_ii(re: f64, mach: f64, te: f64, tw: f64) -> f64 {
    let m = friction::RECOVERY_FACTOR_TURBULENT * 0.2 * mach * mach;
    let big_a = (m * te / tw).sqrt();
    let big_b = (1.0 + m) * te / tw - 1.0;
    let d = (big_b * big_b + 4.0 * big_a * big_a).sqrt();
    let f_c = m / (((2.0 * big_a * big_a - big_b) / d).asin() + (big_b / d).asin()).powi(2);
    let mu_e_mu_w = arcc::atmosphere::sutherland_viscosity_pa_s(te)
        / arcc::atmosphere::sutherland_viscosity_pa_s(tw);
    karman_schoenherr(re * mu_e_mu_w / f_c) / f_c
}

/// Sommer & Short's reference temperature (NACA TN 3391, 1955),
/// `T'/Te = 1 + 0.035 M² + 0.45 (Tw/Te − 1)`, with Kármán–Schoenherr at the reference state.
fn sommer_short(re: f64, mach: f64, te: f64, tw: f64) -> f64 {
    let t = 1.0 + 0.035 * mach * mach + 0.45 * (tw / te - 1.0);
    let mu = arcc::atmosphere::sutherland_viscosity_pa_s(te)
        / arcc::atmosphere::sutherland_viscosity_pa_s(te * t);
    karman_schoenherr(re * mu / t) / t
}

#[test]
fn val_compressible_friction_against_van_driest_ii_and_reference_temperature() {
    // Compared as Cf/Cf_inc(Re) of each method, so that the incompressible laws (checked above)
    // do not enter. Against the independent Van Driest II with Kármán–Schoenherr, adiabatic and
    // cooled walls, M 1–10, Re 1e7–1e9: 4 %, the bound on the two incompressible laws' difference
    // (previous test) at the transformed Reynolds number. Against Sommer & Short's reference temperature,
    // M 1–3: 12 %, the spread between reference-temperature methods and Van Driest II seen in
    // comparisons such as Hopkins & Inouye (1971)
    // (reference-temperature methods fall further below Van Driest II at higher Mach).
    let te = 220.0;
    for re in [1e7, 1e8, 1e9] {
        let ks0 = karman_schoenherr(re);
        let ps0 = friction::cf_incompressible(re);
        for mach in [1.0, 2.0, 3.0, 5.0, 8.0, 10.0] {
            let taw = friction::adiabatic_wall_temperature_k(te, mach);
            for tw in [taw, 0.5 * taw + 0.5 * te] {
                let model = friction::cf_compressible(re, mach, te, tw) / ps0;
                let vd = van_driest_ii(re, mach, te, tw) / ks0;
                assert!(
                    (model / vd - 1.0).abs() < 0.04,
                    "M {mach}, Re {re:e}, Tw {tw}: {model} vs VD-II {vd}"
                );
                if mach <= 3.0 {
                    let ss = sommer_short(re, mach, te, tw) / ks0;
                    assert!(
                        (model / ss - 1.0).abs() < 0.12,
                        "M {mach}, Re {re:e}, Tw {tw}: {model} vs Sommer-Short {ss}"
                    );
                }
            }
        }
    }
}
