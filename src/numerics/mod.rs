//! Numerical building blocks shared by the physics models.
//!
//! * [`brent`]: one bracketed scalar root finder with typed failures, and [`brent_near`], its
//!   warm-started form that grows a bracket around a guess.
//! * [`newton_near`]: Newton's step from a guess with a slope carried over from the previous
//!   call, then secant steps; the fast path before `brent_near`.

mod newton;
mod root;

pub use newton::{newton_near, Side, Trail, WARM_START_POINTS};
pub use root::{brent, brent_near, Root, RootError};
