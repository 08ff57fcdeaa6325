//! Thermochemistry of the H/O/N/Ar system: NASA 7-coefficient species data, ideal-gas
//! mixture properties, chemical equilibrium by Gibbs minimisation (the element-potential
//! method of Gordon & McBride, NASA RP-1311) at fixed (T,p), (h,p) and (s,p), rocket
//! performance (chamber, throat, exit, c*, Cf, Isp) and air/H2 combustion.
//!
//! Everything is SI. Specific quantities are per kg of mixture; enthalpies include the
//! enthalpies of formation (the 298.15 K elements in their reference states are zero).
//!
//! ```
//! use arcc::thermo::{equilibrium_tp, Mixture};
//! let reactants = Mixture::parse("H2=2,O2=1").unwrap();
//! let s = equilibrium_tp(&reactants.elements().unwrap(), 3000.0, 10.0e5, None).unwrap();
//! assert!(s.mole_fraction("H2O") > 0.7);
//! ```

pub mod combustion;
pub mod data;
pub mod equilibrium;
pub mod error;
pub mod mixture;
pub mod propellants;
pub mod rocket;
pub mod species;

pub use combustion::{h2_air_flame, h2_air_reactants};
pub use equilibrium::{
    equilibrium_hp, equilibrium_sp, equilibrium_tp, frozen_hp, frozen_sp, frozen_tp,
    EquilibriumState,
};
pub use error::ThermoError;
pub use mixture::{dry_air, ElementBudget, FrozenProperties, Mixture};
pub use propellants::{Propellant, LH2, LO2};
pub use rocket::{
    rocket_performance, NozzleExit, NozzlePerformance, NozzleStation, RocketInput,
    RocketPerformance,
};
