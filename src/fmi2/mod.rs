//! The FMI 2.0 co-simulation export layer, written once and shared by every FMU crate.
//!
//! A model implements [`Model`] and declares its variables with [`crate::fmi2_variables!`];
//! [`crate::export_fmi2!`] then emits every `fmi2*` function. The layer owns the call-sequence
//! state machine ([`state_machine`]), value checks (type, causality, finiteness, range), FMU
//! state get/set/serialize, panic containment ([`guard`]) and logging ([`logger`]).

pub mod description;
pub mod export;
mod export_macro;
pub mod ffi;
pub mod guard;
pub mod instance;
pub mod logger;
pub mod model;
pub mod state_machine;
pub mod variables;

pub use instance::Instance;
pub use model::{Model, ModelError};
pub use state_machine::{Call, State};
pub use variables::{Causality, SetPhase, Values, VarType, Variability, Variable};
