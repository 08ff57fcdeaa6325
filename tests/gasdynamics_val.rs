//! `src/gasdynamics` against outside truth: the closed forms of NACA Report 1135 (1953),
//! recomputed here in their own algebra without calling the code under test, at seeded
//! pseudo-random points; and values printed in the NACA 1135 tables.
//!
//! Every closed form below is an elementary expression of M and γ. The code and the reference
//! use different but equivalent algebra, so they agree to a few ulps times the condition
//! number of the expression: powers `ψ^e` with `e = γ/(γ−1)` up to 21 (γ = 1.05) amplify one
//! ulp of ψ by e, so relative differences up to about 1e-14 are expected. The required 1e-10
//! (the ARCC engine issue) leaves four orders of margin; each test prints its worst case.

use arcc::gasdynamics::{
    fanno, isentropic, mach_from_fanno_length, mach_from_prandtl_meyer, mach_from_rayleigh_t0,
    normal_shock, oblique_shock, prandtl_meyer_rad, rayleigh, theta_from_beta, theta_max,
    Isentropic, ShockBranch,
};
use std::f64::consts::{FRAC_PI_2, PI};

/// A 64-bit linear congruential generator (Knuth's MMIX constants), for reproducible points.
struct Lcg(u64);

impl Lcg {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Points tried per relation.
const N: usize = 2_000;
/// The accuracy the ARCC engine issue asks of every closed form (see the module doc).
const TOL: f64 = 1e-10;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// A γ between monatomic-plus (1.67) and a hot, heavy exhaust (1.05).
fn gamma(r: &mut Lcg) -> f64 {
    r.uniform(1.05, 1.67)
}

#[test]
fn val_isentropic_naca1135_closed_forms() {
    let mut r = Lcg(1135);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let g = gamma(&mut r);
        let m = r.uniform(0.01, 20.0);
        // NACA 1135 eqs. 43–45 and 80, written as the report prints them (static over total).
        let t_t0 = 1.0 / (1.0 + (g - 1.0) / 2.0 * m * m);
        let p_p0 = (1.0 + (g - 1.0) / 2.0 * m * m).powf(-g / (g - 1.0));
        let rho_rho0 = (1.0 + (g - 1.0) / 2.0 * m * m).powf(-1.0 / (g - 1.0));
        let a_astar =
            ((2.0 + (g - 1.0) * m * m) / (g + 1.0)).powf((g + 1.0) / (2.0 * (g - 1.0))) / m;
        let flux =
            g.sqrt() * m / (1.0 + (g - 1.0) / 2.0 * m * m).powf((g + 1.0) / (2.0 * (g - 1.0)));
        let s = Isentropic::at(m, g);
        for (code, truth) in [
            (1.0 / s.t0_t, t_t0),
            (1.0 / s.p0_p, p_p0),
            (1.0 / s.rho0_rho, rho_rho0),
            (s.area_ratio, a_astar),
            (isentropic::mass_flux_parameter(m, g), flux),
        ] {
            worst = worst.max(rel(code, truth));
        }
        if m > 1.0 {
            worst = worst.max(rel(s.mach_angle_rad, (1.0 / m).asin()));
        }
        // Inverses: the reference forward relation at the returned Mach number.
        let back = isentropic::mach_from_p0_p(1.0 / p_p0, g).unwrap();
        worst = worst.max(rel(back, m));
        let back = isentropic::mach_from_area_ratio(a_astar, g, m > 1.0).unwrap();
        let a_back = ((2.0 + (g - 1.0) * back * back) / (g + 1.0))
            .powf((g + 1.0) / (2.0 * (g - 1.0)))
            / back;
        worst = worst.max(rel(a_back, a_astar));
    }
    println!("isentropic: worst relative difference {worst:.2e}");
    assert!(worst < TOL, "{worst:e}");
}

#[test]
fn val_normal_shock_naca1135_closed_forms() {
    let mut r = Lcg(93);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let g = gamma(&mut r);
        let m = r.uniform(1.0, 25.0);
        let m2 = m * m;
        // NACA 1135 eqs. 93–96 in the report's "1 + …" forms, and eq. 99 by the route
        // p02/p01 = (p2/p1)(p02/p2)/(p01/p1) with the isentropic eq. 44 on both sides.
        let p2_p1 = 1.0 + 2.0 * g / (g + 1.0) * (m2 - 1.0);
        let rho2_rho1 = (g + 1.0) * m2 / (2.0 + (g - 1.0) * m2);
        let t2_t1 = (2.0 * g * m2 - (g - 1.0)) * ((g - 1.0) * m2 + 2.0) / ((g + 1.0).powi(2) * m2);
        let mach2 = ((1.0 + (g - 1.0) / 2.0 * m2) / (g * m2 - (g - 1.0) / 2.0)).sqrt();
        let p0p = |x: f64| (1.0 + (g - 1.0) / 2.0 * x * x).powf(g / (g - 1.0));
        let p02_p1 = p2_p1 * p0p(mach2);
        let p02_p01 = p02_p1 / p0p(m);
        let s = normal_shock(m, g).unwrap();
        for (code, truth) in [
            (s.mach2, mach2),
            (s.p2_p1, p2_p1),
            (s.t2_t1, t2_t1),
            (s.rho2_rho1, rho2_rho1),
            (s.p02_p01, p02_p01),
            (s.p02_p1, p02_p1),
        ] {
            worst = worst.max(rel(code, truth));
        }
    }
    println!("normal shock: worst relative difference {worst:.2e}");
    assert!(worst < TOL, "{worst:e}");
}

/// The three real roots, ascending, of `x³ + b x² + c x + d` (Viète's trigonometric form).
fn cubic_roots(b: f64, c: f64, d: f64) -> [f64; 3] {
    let q = (b * b - 3.0 * c) / 9.0;
    let rr = (2.0 * b * b * b - 9.0 * b * c + 27.0 * d) / 54.0;
    let th = (rr / q.powf(1.5)).clamp(-1.0, 1.0).acos();
    let mut x =
        [0.0, 1.0, 2.0].map(|k| -2.0 * q.sqrt() * ((th + 2.0 * PI * k) / 3.0).cos() - b / 3.0);
    x.sort_by(f64::total_cmp);
    x
}

/// θ(β) by Anderson eq. 4.17 in the report's form `cot θ = tan β [((γ+1)M²)/(2(M² sin²β − 1)) − 1]`
/// (NACA 1135 eq. 139).
fn theta_ref(m: f64, beta: f64, g: f64) -> f64 {
    let sb = beta.sin();
    let cot = beta.tan() * ((g + 1.0) * m * m / (2.0 * (m * m * sb * sb - 1.0)) - 1.0);
    (1.0 / cot).atan()
}

#[test]
fn val_oblique_shock_naca1135_cubic_and_detachment() {
    let mut r = Lcg(150);
    let (mut worst_beta, mut worst_ratio, mut worst_max): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for _ in 0..N {
        let g = gamma(&mut r);
        let m = r.uniform(1.05, 15.0);
        let m2 = m * m;
        // Detachment, NACA 1135 eq. 168.
        let sin2_max = (((g + 1.0) / 4.0 * m2 - 1.0)
            + ((g + 1.0) * ((g + 1.0) / 16.0 * m2 * m2 + (g - 1.0) / 2.0 * m2 + 1.0)).sqrt())
            / (g * m2);
        let beta_max = sin2_max.sqrt().asin();
        let t_max = theta_ref(m, beta_max, g);
        let (t_code, b_code) = theta_max(m, g);
        worst_max = worst_max.max(rel(t_code, t_max)).max(rel(b_code, beta_max));
        // θ_max is the maximum of θ(β): no β of a fine grid exceeds it.
        for k in 1..200 {
            let mu = (1.0 / m).asin();
            let b = mu + (FRAC_PI_2 - mu) * f64::from(k) / 200.0;
            assert!(theta_ref(m, b, g) <= t_max * (1.0 + 1e-14));
        }
        // A deflection away from the double roots of the cubic (θ → 0 and θ → θ_max), where
        // the cubic's roots, not our β, lose half their digits.
        let theta = r.uniform(0.05, 0.95) * t_max;
        let (st, ct) = theta.sin_cos();
        // NACA 1135 eq. 150: sin⁶β + b sin⁴β + c sin²β + d = 0.
        let b = -(m2 + 2.0) / m2 - g * st * st;
        let c = (2.0 * m2 + 1.0) / (m2 * m2) + ((g + 1.0).powi(2) / 4.0 + (g - 1.0) / m2) * st * st;
        let d = -ct * ct / (m2 * m2);
        let roots = cubic_roots(b, c, d);
        for (branch, root) in [
            (ShockBranch::Weak, roots[1]),
            (ShockBranch::Strong, roots[2]),
        ] {
            let s = oblique_shock(m, theta, g, branch).unwrap();
            let beta = root.sqrt().asin();
            worst_beta = worst_beta.max((s.beta_rad - beta).abs());
            // The jump, NACA 1135 eqs. 128–132 at the code's β.
            let mn2 = m2 * s.beta_rad.sin().powi(2);
            let p2_p1 = (2.0 * g * mn2 - (g - 1.0)) / (g + 1.0);
            let rho2_rho1 = (g + 1.0) * mn2 / ((g - 1.0) * mn2 + 2.0);
            let m2n = (((g - 1.0) * mn2 + 2.0) / (2.0 * g * mn2 - (g - 1.0))).sqrt();
            let mach2 = m2n / (s.beta_rad - theta).sin();
            let p0p = |x: f64| (1.0 + (g - 1.0) / 2.0 * x * x).powf(g / (g - 1.0));
            let p02_p01 = p2_p1 * p0p(mach2) / p0p(m);
            for (code, truth) in [
                (s.p2_p1, p2_p1),
                (s.rho2_rho1, rho2_rho1),
                (s.t2_t1, p2_p1 / rho2_rho1),
                (s.mach2, mach2),
                (s.mach_n2, m2n),
                (s.mach_n1, mn2.sqrt()),
                (s.p02_p01, p02_p01),
            ] {
                worst_ratio = worst_ratio.max(rel(code, truth));
            }
            // And θ(β) of the code's β is the deflection asked for.
            worst_ratio = worst_ratio.max(rel(theta_ref(m, s.beta_rad, g), theta));
            worst_ratio = worst_ratio.max(rel(theta_from_beta(m, s.beta_rad, g), theta));
        }
    }
    println!(
        "oblique shock: worst |Δβ| {worst_beta:.2e} rad, ratios {worst_ratio:.2e}, θ_max/β_max {worst_max:.2e}"
    );
    assert!(worst_beta < TOL && worst_ratio < TOL && worst_max < TOL);
}

#[test]
fn val_prandtl_meyer_naca1135_eq171() {
    let mut r = Lcg(171);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let g = gamma(&mut r);
        let m = r.uniform(1.0001, 30.0);
        let lam = ((g - 1.0) / (g + 1.0)).sqrt();
        let beta = (m * m - 1.0).sqrt();
        let nu = (lam * beta).atan() / lam - beta.atan();
        worst = worst.max(rel(prandtl_meyer_rad(m, g), nu));
        let back = mach_from_prandtl_meyer(nu, g).unwrap();
        let beta = (back * back - 1.0).sqrt();
        worst = worst.max(rel((lam * beta).atan() / lam - beta.atan(), nu));
    }
    println!("Prandtl-Meyer: worst relative difference {worst:.2e}");
    assert!(worst < TOL, "{worst:e}");
}

#[test]
fn val_naca1135_table_values() {
    // NACA 1135 Tables I and II (γ = 1.4), printed to five significant digits: a tolerance of
    // half a unit in the last printed digit.
    let s = Isentropic::at(2.0, 1.4);
    assert!((s.p0_p - 7.824_4).abs() < 5e-5);
    assert!((s.area_ratio - 1.687_5).abs() < 5e-5);
    let n = normal_shock(2.0, 1.4).unwrap();
    assert!((n.mach2 - 0.577_35).abs() < 5e-6);
    assert!((n.p02_p01 - 0.720_87).abs() < 5e-6);
    assert!((n.p2_p1 - 4.5).abs() < 1e-14 && (n.t2_t1 - 1.687_5).abs() < 5e-5);
    assert!((prandtl_meyer_rad(2.0, 1.4).to_degrees() - 26.379_8).abs() < 5e-5);
    // NACA 1135 Chart 2 (and Anderson, Table A.4): θ_max = 22.97° at M = 2.
    assert!((theta_max(2.0, 1.4).0.to_degrees() - 22.97).abs() < 5e-3);
    // Anderson Example 4.1 / NACA 1135 Chart 2: M = 3, θ = 20°: β = 37.76° (weak).
    let w = oblique_shock(3.0, 20f64.to_radians(), 1.4, ShockBranch::Weak).unwrap();
    assert!((w.beta_rad.to_degrees() - 37.76).abs() < 5e-3);
}

#[test]
fn val_fanno_and_rayleigh_shapiro_closed_forms() {
    // Shapiro 1953 Tables 6.1 and 7.1 in the "1 + (γ−1)/2 M²" forms (Anderson eqs. 3.89–3.107).
    let mut r = Lcg(1953);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let g = gamma(&mut r);
        let m = r.uniform(0.05, 10.0);
        let m2 = m * m;
        let h = 1.0 + (g - 1.0) / 2.0 * m2;
        let f = fanno(m, g).unwrap();
        let fl = (1.0 - m2) / (g * m2) + (g + 1.0) / (2.0 * g) * ((g + 1.0) / 2.0 * m2 / h).ln();
        for (code, truth) in [
            (f.t_tstar, (g + 1.0) / 2.0 / h),
            (f.p_pstar, ((g + 1.0) / 2.0 / h).sqrt() / m),
            (f.rho_rhostar, (h / ((g + 1.0) / 2.0)).sqrt() / m),
            (f.v_vstar, m * ((g + 1.0) / 2.0 / h).sqrt()),
            (
                f.p0_p0star,
                (h / ((g + 1.0) / 2.0)).powf((g + 1.0) / (2.0 * (g - 1.0))) / m,
            ),
        ] {
            worst = worst.max(rel(code, truth));
        }
        // 4fL*/D vanishes at M = 1: compare absolutely, scaled by its size.
        worst = worst.max((f.four_f_lmax_d - fl).abs() / fl.abs().max(1.0));
        if (m - 1.0).abs() > 0.05 {
            // Away from the sonic point, where dM/d(4fL*/D) is infinite.
            let back = mach_from_fanno_length(fl, g, m > 1.0).unwrap();
            worst = worst.max(rel(back, m) * (1.0 - m2).abs().min(1.0));
        }
        let ray = rayleigh(m, g).unwrap();
        let t0 = 2.0 * (g + 1.0) * m2 * h / (1.0 + g * m2).powi(2);
        for (code, truth) in [
            (ray.p_pstar, (1.0 + g) / (1.0 + g * m2)),
            (ray.t_tstar, ((1.0 + g) * m / (1.0 + g * m2)).powi(2)),
            (ray.v_vstar, (1.0 + g) * m2 / (1.0 + g * m2)),
            (ray.t0_t0star, t0),
            (
                ray.p0_p0star,
                (1.0 + g) / (1.0 + g * m2) * (h / ((g + 1.0) / 2.0)).powf(g / (g - 1.0)),
            ),
        ] {
            worst = worst.max(rel(code, truth));
        }
        if (m - 1.0).abs() > 0.05 {
            let back = mach_from_rayleigh_t0(t0, g, m > 1.0).unwrap();
            worst = worst.max(rel(back, m) * (1.0 - m2).abs().min(1.0));
        }
    }
    // The inverses are weighted by |1 − M²| (at most 1): their condition number near M = 1.
    println!("Fanno and Rayleigh: worst relative difference {worst:.2e}");
    assert!(worst < TOL, "{worst:e}");
}
