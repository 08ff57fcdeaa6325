//! Vehicle dynamics: a point-mass vehicle with a pitch degree of freedom over a rotating
//! WGS-84 Earth with J2 gravity, from the runway roll to orbit.
//!
//! The state is inertial (Earth-centred, aligned with ECEF at t = 0); the vehicle flies
//! wings-level in the vertical plane of its Earth-relative velocity. Forces arrive as
//! inputs (thrust in body axes, lift and drag in wind axes) and are held over each step.

pub mod apsides_j2;
pub mod earth;
pub mod frames;
pub mod gravity;
pub mod ground;
pub mod navigation;
pub mod orbit;
pub mod params;
pub mod tanks;
pub mod vehicle;

pub use navigation::Navigation;
pub use params::{DynamicsError, VehicleInputs, VehicleParams};
pub use vehicle::{Mode, Vehicle};
