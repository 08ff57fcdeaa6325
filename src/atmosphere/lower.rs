//! The lower atmosphere, -5 to 86 km: seven geopotential layers of linear molecular-scale
//! temperature (NOAA-S/T 76-1562, Table 4) and the molecular-weight ratio of 80-86 km (Table 8).

use super::constants::{
    speed_of_sound_m_s, sutherland_viscosity_pa_s, G0_M_S2, M0_KG_KMOL, P0_PA, R0_M,
    R_STAR_J_KMOL_K, T0_K,
};
use super::AtmosphereState;
use std::sync::OnceLock;

/// Layer bases H_b (geopotential m') and molecular-scale temperature gradients L_M,b (K/m'),
/// Table 4. The last base, 84 852 m', is geometric 86 km.
const LAYERS: [(f64, f64); 7] = [
    (0.0, -6.5e-3),
    (11_000.0, 0.0),
    (20_000.0, 1.0e-3),
    (32_000.0, 2.8e-3),
    (47_000.0, 0.0),
    (51_000.0, -2.8e-3),
    (71_000.0, -2.0e-3),
];

/// The hydrostatic constant g0 M0 / R* (K/m').
const G0_M0_OVER_R_K_M: f64 = G0_M_S2 * M0_KG_KMOL / R_STAR_J_KMOL_K;

/// M/M0 at geometric 80.0, 80.5, ..., 86.0 km (Table 8); linear between entries.
const MOLAR_MASS_RATIO: [f64; 13] = [
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870, 0.999829, 0.999786,
    0.999741, 0.999694, 0.999641, 0.999579,
];
const RATIO_START_M: f64 = 80_000.0;
const RATIO_STEP_M: f64 = 500.0;

/// One layer: base geopotential altitude, base T_M, gradient, and base pressure.
#[derive(Clone, Copy, Debug)]
struct Layer {
    h_base_m: f64,
    tm_base_k: f64,
    lapse_k_m: f64,
    p_base_pa: f64,
}

/// The layer table with base temperatures and pressures computed once from the standard's
/// defining values (the published P_b of Table 4 are these, rounded).
fn layers() -> &'static [Layer; 7] {
    static TABLE: OnceLock<[Layer; 7]> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut out = [Layer {
            h_base_m: 0.0,
            tm_base_k: T0_K,
            lapse_k_m: LAYERS[0].1,
            p_base_pa: P0_PA,
        }; 7];
        for b in 1..7 {
            let prev = out[b - 1];
            let (h_base_m, lapse_k_m) = LAYERS[b];
            let (tm_base_k, p_base_pa) = layer_tm_p(&prev, h_base_m);
            out[b] = Layer {
                h_base_m,
                tm_base_k,
                lapse_k_m,
                p_base_pa,
            };
        }
        out
    })
}

/// Molecular-scale temperature and pressure at geopotential height h inside a layer: linear
/// T_M, and the hydrostatic pressure of a gradient or an isothermal layer.
#[inline]
fn layer_tm_p(layer: &Layer, h_m: f64) -> (f64, f64) {
    let dh_m = h_m - layer.h_base_m;
    if layer.lapse_k_m == 0.0 {
        let p = layer.p_base_pa * (-G0_M0_OVER_R_K_M * dh_m / layer.tm_base_k).exp();
        (layer.tm_base_k, p)
    } else {
        let tm = layer.tm_base_k + layer.lapse_k_m * dh_m;
        let p = layer.p_base_pa * (layer.tm_base_k / tm).powf(G0_M0_OVER_R_K_M / layer.lapse_k_m);
        (tm, p)
    }
}

/// Geopotential altitude H (m') of geometric altitude z (m), H = r0 z / (r0 + z).
#[inline]
pub fn geopotential_m(z_m: f64) -> f64 {
    R0_M * z_m / (R0_M + z_m)
}

/// M/M0 at geometric altitude z (Table 8): 1 below 80 km, linear between the 0.5 km entries.
#[inline]
pub fn molar_mass_ratio(z_m: f64) -> f64 {
    if z_m <= RATIO_START_M {
        return 1.0;
    }
    let x = (z_m - RATIO_START_M) / RATIO_STEP_M;
    let i = (x as usize).min(MOLAR_MASS_RATIO.len() - 2);
    let f = x - i as f64;
    MOLAR_MASS_RATIO[i] + f * (MOLAR_MASS_RATIO[i + 1] - MOLAR_MASS_RATIO[i])
}

/// The atmosphere at geometric altitude z, for -5 km ≤ z ≤ 86 km (not checked here).
#[inline]
pub fn lower_atmosphere(z_m: f64) -> AtmosphereState {
    let h_m = geopotential_m(z_m);
    let table = layers();
    let mut b = 0;
    while b < 6 && h_m >= table[b + 1].h_base_m {
        b += 1;
    }
    let (tm_k, pressure_pa) = layer_tm_p(&table[b], h_m);
    let ratio = molar_mass_ratio(z_m);
    let temperature_k = tm_k * ratio;
    let molar_mass_kg_kmol = M0_KG_KMOL * ratio;
    AtmosphereState {
        temperature_k,
        pressure_pa,
        // ρ = P M0 / (R* T_M), identical to P M / (R* T).
        density_kg_m3: pressure_pa * M0_KG_KMOL / (R_STAR_J_KMOL_K * tm_k),
        // The standard's sound-speed formula uses T_M and M0; T/M is the same ratio.
        speed_of_sound_m_s: speed_of_sound_m_s(tm_k, M0_KG_KMOL),
        dynamic_viscosity_pa_s: sutherland_viscosity_pa_s(temperature_k),
        molar_mass_kg_mol: molar_mass_kg_kmol * 1e-3,
    }
}
