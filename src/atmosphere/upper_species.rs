//! The species of the upper atmosphere and the coefficients of their diffusion equations
//! (NOAA-S/T 76-1562, Part 1, Eq. 33 ff., Tables 3, 6 and 7).

/// Number of species: N2, O, O2, Ar, He, H.
pub const N_SPECIES: usize = 6;
/// Species names, in table order.
pub const SPECIES_NAMES: [&str; N_SPECIES] = ["N2", "O", "O2", "Ar", "He", "H"];
/// Index of each species.
pub const N2: usize = 0;
/// Atomic oxygen.
pub const O: usize = 1;
/// Molecular oxygen.
pub const O2: usize = 2;
/// Argon.
pub const AR: usize = 3;
/// Helium.
pub const HE: usize = 4;
/// Atomic hydrogen.
pub const H: usize = 5;

/// Molar masses M_i (kg/kmol), Table 3.
pub const MOLAR_MASS_KG_KMOL: [f64; N_SPECIES] =
    [28.0134, 15.9994, 31.9988, 39.948, 4.0026, 1.00797];

/// Number densities at 86 km (1/m³), the standard's boundary values of Eq. 33 (H is zero below
/// 150 km).
pub const N7_PER_M3: [f64; 5] = [1.129794e20, 8.6e16, 3.030898e19, 1.3514e18, 7.5817e14];
/// Number density of H at 500 km, the boundary value of the H flux equation (1/m³).
pub const NH_500KM_PER_M3: f64 = 8.0e10;
/// Upward (escape) flux of H, φ (1/(m²·s)), of the H flux equation.
pub const PHI_H_PER_M2_S: f64 = 7.2e11;

/// Thermal-diffusion factors α_i, Table 6.
pub const ALPHA: [f64; N_SPECIES] = [0.0, 0.0, 0.0, 0.0, -0.40, -0.25];
/// Molecular-diffusion coefficient a_i (1/(m·s)) in D_i = a_i/n (T/273.15)^b_i, Table 6.
pub const DIFFUSION_A: [f64; N_SPECIES] = [0.0, 6.986e20, 4.863e20, 4.487e20, 1.700e21, 3.305e21];
/// Exponent b_i, Table 6.
pub const DIFFUSION_B: [f64; N_SPECIES] = [0.0, 0.750, 0.750, 0.870, 0.691, 0.500];

/// Eddy-diffusion coefficient K7 below 95 km (m²/s).
pub const K7_M2_S: f64 = 1.2e2;

/// Vertical-transport terms of Table 7: Q_i (km⁻³), U_i (km), W_i (km⁻³), for O, O2, Ar, He.
const FLUX_Q_KM3: [f64; 4] = [-5.809644e-4, 1.366212e-4, 9.434079e-5, -2.457369e-4];
const FLUX_U_KM: [f64; 4] = [56.90311, 86.0, 86.0, 86.0];
const FLUX_W_KM3: [f64; 4] = [2.706240e-5, 8.333333e-5, 8.333333e-5, 6.666667e-4];
/// The second term of O only, below u = 97 km: q (km⁻³), u (km), w (km⁻³).
const FLUX_O_Q_KM3: f64 = -3.416248e-3;
const FLUX_O_U_KM: f64 = 97.0;
const FLUX_O_W_KM3: f64 = 5.008765e-4;

/// Eddy-diffusion coefficient K (m²/s) at z (m): K7 to 95 km, then falling to 0 at
/// 115 km.
#[inline]
pub fn eddy_diffusion_m2_s(z_m: f64) -> f64 {
    let z_km = z_m * 1e-3;
    if z_km < 95.0 {
        K7_M2_S
    } else if z_km < 115.0 {
        let d = z_km - 95.0;
        K7_M2_S * (1.0 - 400.0 / (400.0 - d * d)).exp()
    } else {
        0.0
    }
}

/// The vertical-transport term v_i/(D_i + K) (1/m) of species `i` (O, O2, Ar or He) at z (m),
/// with the coefficients of Table 7; zero for N2 and H.
#[inline]
pub fn transport_term_per_m(i: usize, z_m: f64) -> f64 {
    if !(O..=HE).contains(&i) {
        return 0.0;
    }
    let k = i - O;
    let z_km = z_m * 1e-3;
    let d = z_km - FLUX_U_KM[k];
    let mut term_per_km = FLUX_Q_KM3[k] * d * d * (-FLUX_W_KM3[k] * d * d * d).exp();
    if i == O && z_km < FLUX_O_U_KM {
        let e = FLUX_O_U_KM - z_km;
        term_per_km += FLUX_O_Q_KM3 * e * e * (-FLUX_O_W_KM3 * e * e * e).exp();
    }
    term_per_km * 1e-3
}

/// Molecular-diffusion coefficient D_i (m²/s) of species `i` in a background of number
/// density `background_per_m3` at temperature T, with a_i and b_i of Table 6.
#[inline]
pub fn molecular_diffusion_m2_s(i: usize, background_per_m3: f64, temperature_k: f64) -> f64 {
    DIFFUSION_A[i] / background_per_m3 * (temperature_k / 273.15).powf(DIFFUSION_B[i])
}
