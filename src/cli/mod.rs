//! The `arcc` command line. Each command lives in its own file; calculators print text by
//! default and one JSON object with `--json`.

use clap::{Parser, Subcommand};

mod check;
mod inspect;
mod package;
mod run;
mod sweep;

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
    /// Simulate an SSP system (.ssd or .ssp) and write CSV results.
    Run(Box<run::Args>),
    /// Print an FMU's identity and variable table.
    Inspect(inspect::Args),
    /// Validate a system's connections, types and units without running it.
    Check(check::Args),
    /// Run a system many times over a parameter grid or a Monte Carlo sample, in parallel.
    Sweep(sweep::Args),
}

/// Runs one parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Package(a) => package::run(a),
        Command::Run(a) => run::run(*a),
        Command::Inspect(a) => inspect::run(a),
        Command::Check(a) => check::run(a),
        Command::Sweep(a) => sweep::run(a),
    }
}
