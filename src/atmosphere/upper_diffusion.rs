//! The right-hand sides of the standard's diffusion equations above 86 km (NOAA-S/T 76-1562,
//! Part 1, Eq. 33 ff.), written as ordinary differential equations in geometric altitude z.
//!
//! For the five heavy species (N2, O, O2, Ar, He) the unknown is y_i = ln n_i and
//!
//! dy_i/dz = -(1/T) dT/dz - (g/(R* T)) (D_i M_i + K M)/(D_i + K)
//!           - α_i D_i/(D_i + K) (1/T) dT/dz - v_i/(D_i + K),
//!
//! which is the standard's n_i = n_i(86 km) (T7/T) exp(-∫ f_i + v_i/(D_i+K) dz) differentiated.
//! As in the standard:
//! - N2 is mixed with the mean molar mass M0 up to 100 km and diffuses with M_N2 above;
//! - O and O2 diffuse through N2 (D_i uses n = n_N2); Ar and He through N2 + O + O2;
//! - the mean molar mass M of the eddy term is M0 up to 100 km and that of the background gas
//!   above (K vanishes at 115 km, so the choice matters only from 100 to 115 km);
//! - above 115 km, K = 0 and the equation is pure diffusive equilibrium with thermal diffusion.
//!
//! For H (150 to 1000 km) the unknown is n_H itself, with the escape flux φ:
//!
//! dn_H/dz = -n_H [(1 + α_H)(1/T) dT/dz + g M_H/(R* T)] - φ / D_H,
//!
//! the derivative of the standard's flux solution anchored at n_H(500 km); D_H uses the sum of
//! the five heavy species. The flux term acts from 150 to 500 km only; above 500 km H is in
//! diffusive equilibrium from its 500 km value. That is what the published tables were computed
//! with: with the flux term kept above 500 km, the pressure at 1000 km comes out 3.2e-4 below
//! Table I (7.5114e-9 against 7.5138e-9 Pa), without it 5e-5 below (measured).

use super::constants::{gravity_m_s2, M0_KG_KMOL, R_STAR_J_KMOL_K};
use super::upper_species::{
    eddy_diffusion_m2_s, molecular_diffusion_m2_s, transport_term_per_m, ALPHA, AR, H, HE,
    MOLAR_MASS_KG_KMOL, N2, O, O2, PHI_H_PER_M2_S,
};
use super::upper_temperature::temperature_and_gradient;

/// Altitude (m) where N2 and the eddy term switch from M0 to the species' own molar masses.
pub const Z_MIXED_M: f64 = 100_000.0;
/// Altitude (m) from which H is computed.
pub const Z_H_START_M: f64 = 150_000.0;
/// Altitude (m) of the H boundary value.
pub const Z_H_ANCHOR_M: f64 = 500_000.0;

/// The five heavy species' ln n (ln(1/m³)).
pub type Heavy = [f64; 5];

/// d(ln n_i)/dz (1/m) of the five heavy species at z, given their ln n. `diffusive` selects the
/// side of the 100 km switch (true: the molar masses of the species, above 100 km).
pub fn heavy_rhs(z_m: f64, y: &Heavy, diffusive: bool) -> Heavy {
    let (t_k, dt_dz_k_m) = temperature_and_gradient(z_m);
    let g_m_s2 = gravity_m_s2(z_m);
    let inv_t_dt = dt_dz_k_m / t_k;
    let g_over_rt = g_m_s2 / (R_STAR_J_KMOL_K * t_k);
    let n: [f64; 5] = y.map(f64::exp);
    let k_m2_s = eddy_diffusion_m2_s(z_m);

    let mut out = [0.0; 5];
    let m_n2 = if diffusive {
        MOLAR_MASS_KG_KMOL[N2]
    } else {
        M0_KG_KMOL
    };
    out[N2] = -inv_t_dt - g_over_rt * m_n2;

    // Backgrounds: N2 for O and O2; N2 + O + O2 for Ar and He.
    let bg_light_per_m3 = n[N2];
    let bg_heavy_per_m3 = n[N2] + n[O] + n[O2];
    let m_bg_heavy = (n[N2] * MOLAR_MASS_KG_KMOL[N2]
        + n[O] * MOLAR_MASS_KG_KMOL[O]
        + n[O2] * MOLAR_MASS_KG_KMOL[O2])
        / bg_heavy_per_m3;
    for i in [O, O2, AR, HE] {
        let (bg_per_m3, m_bg) = if i == O || i == O2 {
            (bg_light_per_m3, MOLAR_MASS_KG_KMOL[N2])
        } else {
            (bg_heavy_per_m3, m_bg_heavy)
        };
        let m_mix = if diffusive { m_bg } else { M0_KG_KMOL };
        let f = if k_m2_s > 0.0 {
            let d_m2_s = molecular_diffusion_m2_s(i, bg_per_m3, t_k);
            let w = d_m2_s / (d_m2_s + k_m2_s);
            g_over_rt * (w * MOLAR_MASS_KG_KMOL[i] + (1.0 - w) * m_mix) + ALPHA[i] * w * inv_t_dt
        } else {
            g_over_rt * MOLAR_MASS_KG_KMOL[i] + ALPHA[i] * inv_t_dt
        };
        out[i] = -inv_t_dt - f - transport_term_per_m(i, z_m);
    }
    out
}

/// dn_H/dz (1/m⁴) at z, given n_H and the heavy species' ln n (z ≥ 150 km, K = 0);
/// `with_flux` selects the side of 500 km (true: below, where the escape flux acts).
pub fn hydrogen_rhs(z_m: f64, n_h_per_m3: f64, heavy: &Heavy, with_flux: bool) -> f64 {
    let (t_k, dt_dz_k_m) = temperature_and_gradient(z_m);
    let g_m_s2 = gravity_m_s2(z_m);
    let equilibrium = -n_h_per_m3
        * ((1.0 + ALPHA[H]) * dt_dz_k_m / t_k
            + g_m_s2 * MOLAR_MASS_KG_KMOL[H] / (R_STAR_J_KMOL_K * t_k));
    if !with_flux {
        return equilibrium;
    }
    let background_per_m3: f64 = heavy.iter().map(|y| y.exp()).sum();
    let d_h_m2_s = molecular_diffusion_m2_s(H, background_per_m3, t_k);
    equilibrium - PHI_H_PER_M2_S / d_h_m2_s
}

/// One classical Runge-Kutta step of the heavy species from z to z + h; the 100 km switch is
/// taken at the step's midpoint, so steps must not straddle 100 km.
pub fn heavy_step(z_m: f64, y: &Heavy, h_m: f64) -> Heavy {
    let diffusive = z_m + 0.5 * h_m > Z_MIXED_M;
    let add = |a: &Heavy, k: &Heavy, s: f64| -> Heavy {
        let mut r = *a;
        for (ri, ki) in r.iter_mut().zip(k) {
            *ri += s * ki;
        }
        r
    };
    let k1 = heavy_rhs(z_m, y, diffusive);
    let k2 = heavy_rhs(z_m + 0.5 * h_m, &add(y, &k1, 0.5 * h_m), diffusive);
    let k3 = heavy_rhs(z_m + 0.5 * h_m, &add(y, &k2, 0.5 * h_m), diffusive);
    let k4 = heavy_rhs(z_m + h_m, &add(y, &k3, h_m), diffusive);
    let mut out = *y;
    for i in 0..5 {
        out[i] += h_m / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

/// One Runge-Kutta step of (heavy species, n_H) together from z to z + h (h may be negative),
/// above 150 km where the heavy species are purely diffusive; the 500 km switch of the flux
/// term is taken at the step's midpoint, so steps must not straddle 500 km.
pub fn hydrogen_step(z_m: f64, y: &Heavy, n_h_per_m3: f64, h_m: f64) -> (Heavy, f64) {
    let with_flux = z_m + 0.5 * h_m < Z_H_ANCHOR_M;
    let rhs = |z: f64, y: &Heavy, n: f64| (heavy_rhs(z, y, true), hydrogen_rhs(z, n, y, with_flux));
    let add = |a: &Heavy, k: &Heavy, s: f64| -> Heavy {
        let mut r = *a;
        for (ri, ki) in r.iter_mut().zip(k) {
            *ri += s * ki;
        }
        r
    };
    let half = 0.5 * h_m;
    let (k1, l1) = rhs(z_m, y, n_h_per_m3);
    let (k2, l2) = rhs(z_m + half, &add(y, &k1, half), n_h_per_m3 + half * l1);
    let (k3, l3) = rhs(z_m + half, &add(y, &k2, half), n_h_per_m3 + half * l2);
    let (k4, l4) = rhs(z_m + h_m, &add(y, &k3, h_m), n_h_per_m3 + h_m * l3);
    let mut out = *y;
    for i in 0..5 {
        out[i] += h_m / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    (
        out,
        n_h_per_m3 + h_m / 6.0 * (l1 + 2.0 * l2 + 2.0 * l3 + l4),
    )
}
