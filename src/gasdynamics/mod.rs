//! Gas dynamics of a perfect gas, shared by the engine and the aerodynamics: each
//! compressible-flow relation exists here once.
//!
//! * [`isentropic`]: stagnation ratios, area–Mach relation and its inverses, mass-flow
//!   parameter (NACA Report 1135).
//! * [`mod@normal_shock`] and [`mod@oblique_shock`]: Rankine–Hugoniot jumps, the weak and strong
//!   oblique shock and its detachment (NACA 1135).
//! * [`prandtl_meyer`]: the expansion fan's turning angle and its inverse (NACA 1135).
//! * [`surface_pressure`]: the exact shock-expansion pressure on a panel that turns the flow.
//! * [`mod@fanno`] and [`mod@rayleigh`]: constant-area flow with friction or with heat addition,
//!   referred to the sonic state (Shapiro 1953, chs. 6 and 7).
//! * [`mod@influence`]: Shapiro's influence coefficients of generalized one-dimensional flow
//!   (Shapiro 1953, Table 8.1; the book's Table 2.4.1.1).
//! * [`duct`]: their integration along a duct, which reports choking as a value.
//!
//! All quantities are SI, angles in radians, and `gamma` is the ratio of specific heats.
//! `docs/gasdynamics.md` lists each relation, its source and the accuracy its tests measure.

mod dopri;
pub mod duct;
mod error;
pub mod fanno;
pub mod influence;
pub mod isentropic;
pub mod normal_shock;
pub mod oblique_shock;
pub mod prandtl_meyer;
pub mod rayleigh;
pub mod surface_pressure;

pub use duct::{integrate_duct, DuctEnd, DuctModel, DuctState};
pub use error::GasdynError;
pub use fanno::{fanno, mach_from_fanno_length, Fanno};
pub use influence::{influence, Differentials, Drivers, InfluenceCoefficients};
pub use isentropic::Isentropic;
pub use normal_shock::{normal_shock, NormalShock};
pub use oblique_shock::{oblique_shock, theta_from_beta, theta_max, ObliqueShock, ShockBranch};
pub use prandtl_meyer::{mach_from_prandtl_meyer, prandtl_meyer_rad};
pub use rayleigh::{mach_from_rayleigh_t0, rayleigh, Rayleigh};
