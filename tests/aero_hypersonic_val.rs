//! The hypersonic panels (issue 11) against exact inviscid theory recomputed here from its
//! defining relations, without the code under test: θ–β–M solved by bisection, the
//! Rankine–Hugoniot pressure jump, the Prandtl–Meyer function inverted by bisection and the
//! isentropic pressure ratio (NACA Report 1135 eqs. 93, 139, 171, 44).

use arcc::aero::hypersonic::{panel_cp, tangent_wedge_cp};

const G: f64 = 1.4;

/// θ(β) at M (NACA 1135 eq. 139 / Anderson, Modern Compressible Flow, eq. 4.17).
fn theta_of_beta(m: f64, b: f64) -> f64 {
    let num = 2.0 / b.tan() * (m * m * b.sin().powi(2) - 1.0);
    let den = m * m * (G + (2.0 * b).cos()) + 2.0;
    (num / den).atan()
}

/// Bisection for the root of `f` on [lo, hi] (f(lo) < 0 < f(hi)), to 1e-15 in x.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-15 {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// The weak-shock Cp of a wedge θ at M: β on [μ, β at θ_max] where θ(β) rises.
fn cp_shock(m: f64, theta: f64) -> f64 {
    let mu = (1.0 / m).asin();
    // β of θ_max: the maximum of θ(β), found by golden-section-free bisection on dθ/dβ.
    let h = 1e-7;
    let slope = |b: f64| -(theta_of_beta(m, b + h) - theta_of_beta(m, b - h));
    let b_max = bisect(slope, mu + 1e-6, std::f64::consts::FRAC_PI_2 - 1e-6);
    assert!(
        theta < theta_of_beta(m, b_max),
        "detached at M {m}, θ {theta}"
    );
    let b = bisect(|b| theta_of_beta(m, b) - theta, mu, b_max);
    let mn2 = (m * b.sin()).powi(2);
    let p2_p1 = 1.0 + 2.0 * G / (G + 1.0) * (mn2 - 1.0);
    (p2_p1 - 1.0) / (0.5 * G * m * m)
}

/// ν(M) (NACA 1135 eq. 171).
fn nu(m: f64) -> f64 {
    let r = (G + 1.0) / (G - 1.0);
    let s = (m * m - 1.0).sqrt();
    r.sqrt() * (s / r.sqrt()).atan() - s.atan()
}

/// The Prandtl–Meyer Cp of an expansion by `turn` at M (p/p0 = (1 + (γ−1)M²/2)^(−γ/(γ−1))).
fn cp_expansion(m: f64, turn: f64) -> f64 {
    let target = nu(m) + turn;
    let m2 = bisect(|x| nu(x) - target, m, 1e4);
    let p = |x: f64| (1.0 + 0.5 * (G - 1.0) * x * x).powf(-G / (G - 1.0));
    (p(m2) / p(m) - 1.0) / (0.5 * G * m * m)
}

/// Exact CN of a flat plate at M 8–20 and α 5–35°: windward weak shock, leeward Prandtl–Meyer.
/// The model must match to 1e-6 (both sides solve the same exact relations; what is left is
/// root-finder and rounding error, and the bisection's 1e-15 in β gives about 1e-12 in Cp);
/// the issue asked for 1 %.
#[test]
fn val_flat_plate_cn_is_exact_shock_expansion_m8_to_20() {
    for m in [8.0, 10.0, 12.0, 15.0, 20.0] {
        for alpha_deg in [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0] {
            let a: f64 = f64::to_radians(alpha_deg);
            let reference = cp_shock(m, a) - cp_expansion(m, a);
            let model = panel_cp(a, m) - panel_cp(-a, m);
            assert!(
                (model / reference - 1.0).abs() < 1e-6,
                "M {m} α {alpha_deg}°: model {model}, exact {reference}"
            );
        }
    }
}

/// The reference discriminates: the former tangent-wedge / similarity-expansion form is
/// +10 % off at M 15, α 35° (issue 11's figure), far outside the 1e-6 above.
#[test]
fn val_tangent_wedge_was_ten_percent_high_at_m15_alpha35() {
    let (m, a) = (15.0_f64, 35f64.to_radians());
    let beta = (m * m - 1.0).sqrt();
    let wedge = tangent_wedge_cp(a, beta) - tangent_wedge_cp(-a, beta);
    let exact = cp_shock(m, a) - cp_expansion(m, a);
    let err = wedge / exact - 1.0;
    // The issue measured +10 %; 9–11 % allows for how it rounded.
    assert!((0.09..0.11).contains(&err), "tangent wedge off by {err}");
}

/// The thickness ridge of the panels: with exact pressures its zero-lift drag
/// ½[Cp(δ) − Cp(−δ)] tan δ tends to Ackeret's 2δ²/β (the linear theory it is matched to at
/// M 4) for a thin ridge: Busemann's second-order terms cancel between the two halves, and
/// the third-order ones leave about 3δ² relative (0.1 % at δ = 0.02 rad; the bound 0.5 %).
/// The default vehicle's ridge is thick (about 10°): its δ_t is solved so that its exact drag
/// at M 4 equals the supersonic thickness drag there (checked to 1e-9, the fixed point's
/// 1e-12 in δ).
#[test]
fn val_thickness_ridge_is_linear_theory_at_small_thickness() {
    let m = 4.0_f64;
    let beta = (m * m - 1.0).sqrt();
    let ridge = |d: f64| 0.5 * (panel_cp(d, m) - panel_cp(-d, m)) * d.tan();
    let d = 0.02;
    let linear = 2.0 * d * d / beta;
    assert!(
        (ridge(d) / linear - 1.0).abs() < 0.005,
        "{} {linear}",
        ridge(d)
    );
    let v = arcc::aero::Vehicle::default();
    let a = arcc::aero::Aerodynamics::new(v).unwrap();
    let p = a.planform();
    let dt = p.thickness_angle_rad;
    // A sanity range: a lifting body of 2400 m³ on 65 m (Sears–Haack × 1.4) at M 4.
    assert!(dt > 0.0 && dt < 0.25, "ridge half-angle {dt} rad");
    let cd_t = p.cd_wave_slender
        * arcc::aero::supersonic::wave_drag_relief(beta, v.span_m, v.reference_length_m);
    assert!(
        (ridge(dt) / cd_t - 1.0).abs() < 1e-9,
        "{} {cd_t}",
        ridge(dt)
    );
    println!(
        "default ridge δ_t = {:.2}°: linear theory would give {:.2}°",
        dt.to_degrees(),
        (cd_t * beta / 2.0).sqrt().to_degrees()
    );
}
