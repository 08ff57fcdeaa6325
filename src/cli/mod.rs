//! The `arcc` command line. Each command lives in its own file; calculators print text by
//! default and one JSON object with `--json`.

use clap::{Parser, Subcommand};

mod atmosphere;
mod guidance;
mod package;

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
    /// The U.S. Standard Atmosphere 1976 at one geometric altitude.
    Atmosphere(atmosphere::Args),
    /// Run the guidance core over scripted navigation inputs from a CSV file.
    Guidance(guidance::Args),
}

/// Runs one parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Package(a) => package::run(a),
        Command::Atmosphere(a) => atmosphere::run(a),
        Command::Guidance(a) => guidance::run(a),
    }
}
