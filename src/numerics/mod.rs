//! Numerical building blocks shared by the physics models.
//!
//! * [`brent`]: one bracketed scalar root finder with typed failures, and [`brent_near`], its
//!   warm-started form that grows a bracket around a guess.

mod root;

pub use root::{brent, brent_near, Root, RootError};
