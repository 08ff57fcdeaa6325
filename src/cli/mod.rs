//! The `arcc` command line. Each command lives in its own file; calculators print text by
//! default and one JSON object with `--json`.

use clap::{Parser, Subcommand};

mod aero;
mod atmosphere;
mod equilibrium;
mod guidance;
mod package;
mod rocket;
mod thermo_json;

/// arcc-cosim: ARCC spaceplane ascent as FMI 2.0 co-simulation units.
#[derive(Debug, Parser)]
#[command(name = "arcc", version, about)]
pub struct Cli {
    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands of `arcc`.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Build the FMU crates in release and write target/fmu/<id>.fmu.
    Package(package::Args),
    /// Aerodynamic coefficients and forces of the default vehicle at one flight condition.
    Aero(aero::Args),
    /// The U.S. Standard Atmosphere 1976 at one geometric altitude.
    Atmosphere(atmosphere::Args),
    /// LO2/LH2 rocket performance: chamber, throat, exit, c*, Cf and Isp.
    Rocket(rocket::Args),
    /// Chemical equilibrium of an H/O/N/Ar mixture at (T,p), (h,p) or (s,p).
    Equilibrium(equilibrium::Args),
    /// Run the guidance core over scripted navigation inputs from a CSV file.
    Guidance(guidance::Args),
}

/// Runs one parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Package(a) => package::run(a),
        Command::Aero(a) => aero::run(a),
        Command::Atmosphere(a) => atmosphere::run(a),
        Command::Rocket(a) => rocket::run(a),
        Command::Equilibrium(a) => equilibrium::run(a),
        Command::Guidance(a) => guidance::run(a),
    }
}
