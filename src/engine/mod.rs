//! The engine. So far its pure-rocket limit ([`rocket`]): the LO2/LH2 rocket engines in the
//! struts firing alone, as the ARCC engine does above the atmosphere. The ducted ejector, ram
//! and scram modes are the ARCC engine issue's.

pub mod arcc;
pub mod phase;
pub mod rocket;
pub mod throttle;

pub use arcc::{ArccEngine, ArccError, ArccInputs, ArccOutputs, ArccParams};
pub use phase::OperatingPhase;
pub use rocket::{RocketEngine, RocketEngineError, RocketEngineOutputs, RocketEngineParams};
