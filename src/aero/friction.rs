//! Turbulent skin friction of the wetted surface, with compressibility by the Van Driest II
//! transformation.
//!
//! * Incompressible mean skin-friction coefficient of a turbulent flat plate:
//!   Prandtl–Schlichting, `Cf = 0.455 / (log10 Re)^2.58` (Schlichting, *Boundary-Layer
//!   Theory*, 7th ed., eq. 21.16; a fit to the Kármán–Schoenherr law within about 3 % for
//!   `1e5 ≤ Re ≤ 1e9`).
//! * Compressibility: the Van Driest II transformation (Van Driest 1956), which Hopkins &
//!   Inouye (AIAA J. 9, 1971) found the most accurate of the flat-plate theories against data
//!   up to M 10; it maps the incompressible law through `F_c` and `F_Rx` (see
//!   [`cf_compressible`]).
//! * Viscosity: Sutherland's law with the USSA 1976 constants
//!   ([`crate::atmosphere::sutherland_viscosity_pa_s`]).

use crate::atmosphere::sutherland_viscosity_pa_s;
use crate::constants::GAMMA_AIR;

/// Turbulent recovery factor, `Pr^(1/3)` with `Pr = 0.71` (Anderson, Hypersonic, §16.3).
pub const RECOVERY_FACTOR_TURBULENT: f64 = 0.892;
/// The lowest Reynolds number at which the turbulent law is applied; below it (the edge of
/// space, where the dynamic pressure is negligible anyway) the coefficient is held constant so
/// that it stays bounded.
pub const REYNOLDS_MIN: f64 = 1.0e5;

/// Incompressible turbulent mean skin-friction coefficient of a flat plate of Reynolds number
/// `reynolds` (Prandtl–Schlichting). `reynolds` is clamped to [`REYNOLDS_MIN`] from below.
#[inline]
pub fn cf_incompressible(reynolds: f64) -> f64 {
    let re = reynolds.max(REYNOLDS_MIN);
    0.455 / re.log10().powf(2.58)
}

/// Mean skin-friction coefficient of a fully rough flat plate of length `length_m` and sand
/// roughness `roughness_m` (Schlichting, *Boundary-Layer Theory*, 7th ed., eq. 21.29:
/// `Cf = (2.87 + 1.58 log10(L/k))^−2.5`, with L/k at least 10); 0 for a smooth wall
/// (`roughness_m ≤ 0`). The power is taken as `1/(w² √w)`, a third of `powf`'s cost on the
/// burner's march, where it is evaluated at every rate.
#[inline]
pub fn cf_fully_rough(length_m: f64, roughness_m: f64) -> f64 {
    if roughness_m <= 0.0 {
        return 0.0;
    }
    let w = 2.87 + 1.58 * (length_m / roughness_m).max(10.0).log10();
    1.0 / (w * w * w.sqrt())
}

/// Adiabatic-wall temperature (K) of a turbulent boundary layer at edge temperature
/// `edge_temperature_k` and Mach `mach`.
#[inline]
pub fn adiabatic_wall_temperature_k(edge_temperature_k: f64, mach: f64) -> f64 {
    edge_temperature_k * (1.0 + RECOVERY_FACTOR_TURBULENT * 0.5 * (GAMMA_AIR - 1.0) * mach * mach)
}

/// The wall temperature (K): the adiabatic-wall temperature, limited smoothly to
/// `wall_temperature_max_k` (a radiation-cooled wall does not follow the recovery temperature
/// beyond its material limit). `Tw = (Taw⁻⁴ + Tmax⁻⁴)^(−1/4)`.
#[inline]
pub fn wall_temperature_k(edge_temperature_k: f64, mach: f64, wall_temperature_max_k: f64) -> f64 {
    let taw = adiabatic_wall_temperature_k(edge_temperature_k, mach);
    let a = (edge_temperature_k / taw).powi(4);
    let b = (edge_temperature_k / wall_temperature_max_k).powi(4);
    edge_temperature_k / (a + b).sqrt().sqrt()
}

/// Compressible turbulent mean skin-friction coefficient (based on the edge dynamic pressure)
/// by the Van Driest II transformation, for edge Mach `mach`, edge Reynolds number `reynolds`,
/// edge temperature and wall temperature (K):
/// `Cf = Cf_inc(Re F_Rx) / F_c`, `F_c = m / (asin a + asin b)²`, `F_Rx = (μe/μw) / F_c`, with
/// `m = r (γ−1)/2 M²`, `A = sqrt(m Te/Tw)`, `B = (1 + m) Te/Tw − 1`,
/// `a = (2A² − B)/sqrt(B² + 4A²)`, `b = B/sqrt(B² + 4A²)` (Van Driest 1956; the functions as
/// tabulated by Hopkins & Inouye, AIAA J. 9, 1971).
#[inline]
pub fn cf_compressible(
    reynolds: f64,
    mach: f64,
    edge_temperature_k: f64,
    wall_temperature_k: f64,
) -> f64 {
    let m = RECOVERY_FACTOR_TURBULENT * 0.5 * (GAMMA_AIR - 1.0) * mach * mach;
    let te_tw = edge_temperature_k / wall_temperature_k;
    let a2 = m * te_tw;
    let b = (1.0 + m) * te_tw - 1.0;
    let f_c = if a2 < 1e-10 {
        // The incompressible limit (M → 0 with the wall at the recovery temperature).
        1.0
    } else {
        let d = (b * b + 4.0 * a2).sqrt();
        let s = ((2.0 * a2 - b) / d).clamp(-1.0, 1.0).asin() + (b / d).clamp(-1.0, 1.0).asin();
        m / (s * s)
    };
    let mu_e_mu_w = sutherland_viscosity_pa_s(edge_temperature_k)
        / sutherland_viscosity_pa_s(wall_temperature_k);
    cf_incompressible(reynolds * mu_e_mu_w / f_c) / f_c
}

/// Reynolds number `ρ V L / μ(T)` of a body of length `length_m` (Sutherland viscosity).
#[inline]
pub fn reynolds_number(
    density_kg_m3: f64,
    speed_m_s: f64,
    length_m: f64,
    temperature_k: f64,
) -> f64 {
    density_kg_m3 * speed_m_s * length_m / sutherland_viscosity_pa_s(temperature_k)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Schlichting's eq. 21.29 as written, w^−2.5 by `powf`, at L/k of 10 (the floor) to 1e7;
    /// 4 ulp: the two forms round differently.
    #[test]
    fn fully_rough_is_schlichting_eq_21_29() {
        for (l, k) in [(1.0_f64, 0.2_f64), (1.0, 0.1), (3.0, 1e-4), (10.0, 1e-6)] {
            let w: f64 = 2.87 + 1.58 * f64::log10((l / k).max(10.0));
            let cf = cf_fully_rough(l, k);
            assert!(
                (cf - w.powf(-2.5)).abs() <= 4.0 * f64::EPSILON * cf,
                "{l} {k}"
            );
        }
        assert_eq!(cf_fully_rough(1.0, 0.0), 0.0);
    }

    #[test]
    fn compressibility_lowers_cf() {
        let re = 1e7;
        let cf0 = cf_compressible(re, 0.0, 220.0, 220.0);
        assert!((cf0 - cf_incompressible(re)).abs() < 1e-12);
        let tw = adiabatic_wall_temperature_k(220.0, 3.0);
        assert!(cf_compressible(re, 3.0, 220.0, tw) < 0.8 * cf0);
    }
}
