//! Physical constants used across the core, each defined once, with its source.
//!
//! The U.S. Standard Atmosphere 1976 keeps its own adopted gas constant
//! (`atmosphere::R_STAR_J_KMOL_K`, 8 314.32 J/(kmol·K)), because the standard's tables are
//! computed with it and the atmosphere model reproduces those tables; every other model uses
//! [`R_UNIVERSAL_J_MOL_K`].

/// Standard acceleration of gravity g0 (m/s²), exact by definition (3rd CGPM, 1901); also the
/// USSA 1976 sea-level value. Used for specific impulse in seconds, load factors and the
/// geopotential altitude.
pub const G0_M_S2: f64 = 9.806_65;

/// Molar gas constant R (J/(mol·K)), exact since the 2019 SI redefinition (CODATA 2018:
/// R = N_A k = 8.314 462 618… J/(mol·K), here to the 10 significant digits CODATA publishes).
pub const R_UNIVERSAL_J_MOL_K: f64 = 8.314_462_618;

/// Ratio of specific heats of air, γ = 1.4 (diatomic ideal gas, cp/cv = 7/5; the value
/// adopted by USSA 1976 for the speed of sound and by NACA Report 1135 for its tables).
pub const GAMMA_AIR: f64 = 1.4;

/// Mean molar mass of sea-level dry air (kg/mol), USSA 1976 (NOAA-S/T 76-1562, Table 3:
/// M0 = 28.9644 kg/kmol, defined there once as `atmosphere::M0_KG_KMOL`).
pub const AIR_MOLAR_MASS_KG_MOL: f64 = crate::atmosphere::M0_KG_KMOL / 1000.0;
