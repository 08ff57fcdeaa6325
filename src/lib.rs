//! # arcc
//!
//! The physics core and tooling of arcc-cosim: the ascent of an airbreathing-rocket-combined-
//! cycle (ARCC) single-stage-to-orbit spaceplane, after Yamanaka & Maita, *Fundamentals of the
//! ARCC Engine & Design of the ARCC Engine Powered SSTO Vehicle*.
//!
//! The physics modules know nothing of FMI; [`fmi2`] is the export layer that the thin crates
//! under `fmus/` use to become FMI 2.0 co-simulation FMUs.
#![deny(missing_docs)]

pub mod aero;
pub mod atmosphere;
pub mod cli;
pub mod constants;
pub mod dynamics;
pub mod engine;
pub mod fmi2;
pub mod gasdynamics;
pub mod guidance;
pub mod master;
pub mod numerics;
pub mod outfile;
pub mod packaging;
pub mod plot;
pub mod thermo;
pub mod units;
pub mod validation;
