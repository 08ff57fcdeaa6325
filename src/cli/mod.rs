//! The `arcc` command line. Each command lives in its own file; calculators print text by
//! default and one JSON object with `--json`.

use clap::{Parser, Subcommand};

mod aero;
mod atmosphere;
mod check;
mod engine;
mod equilibrium;
mod gasdyn;
mod gasdyn_duct;
mod guidance;
mod inspect;
mod json;
mod limits;
mod package;
mod rocket;
mod run;
mod ssd_connectors;
mod study_file;
mod sweep;
mod thermo_text;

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
    /// Build the FMU crates in release and write target/fmu/ID.fmu (ID the model identifier).
    Package(package::Args),
    /// Aerodynamic coefficients and forces of the default vehicle at one flight condition.
    Aero(aero::Args),
    /// The U.S. Standard Atmosphere 1976 at one geometric altitude.
    Atmosphere(atmosphere::Args),
    /// LO2/LH2 rocket performance: chamber, throat, exit, c*, Cf and Isp.
    Rocket(rocket::Args),
    /// The ARCC engine at one flight condition: stations, thrust, Isp, air flow, phase.
    Engine(engine::Args),
    /// Chemical equilibrium of an H/O/N/Ar mixture at (T,p), (h,p) or (s,p).
    Equilibrium(equilibrium::Args),
    /// Compressible-flow calculator: isentropic, shocks, Prandtl-Meyer, Fanno, Rayleigh, duct.
    Gasdyn(gasdyn::Args),
    /// Run the guidance core over scripted navigation inputs from a CSV file.
    Guidance(guidance::Args),
    /// Simulate an SSP system (.ssd or .ssp) and write CSV results.
    Run(Box<run::Args>),
    /// Print an FMU's identity and variable table.
    Inspect(inspect::Args),
    /// Validate a system's connections, types and units from the model descriptions; no FMU
    /// code runs unless --load is given.
    Check(check::Args),
    /// Compare (or with --write rewrite) each component's ssd:Connectors with its FMU's
    /// outputs and connected inputs, so that other SSP masters can run the file.
    SsdConnectors(ssd_connectors::Args),
    /// Run a system many times over a parameter grid or a Monte Carlo sample, in parallel.
    Sweep(sweep::Args),
}

/// Runs one parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    crate::master::interrupt::install();
    let r = dispatch(cli);
    crate::master::tempdirs::remove_run_dir();
    r
}

fn dispatch(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Package(a) => package::run(a),
        Command::Aero(a) => aero::run(a),
        Command::Atmosphere(a) => atmosphere::run(a),
        Command::Rocket(a) => rocket::run(a),
        Command::Engine(a) => engine::run(a),
        Command::Equilibrium(a) => equilibrium::run(a),
        Command::Gasdyn(a) => gasdyn::run(a),
        Command::Guidance(a) => guidance::run(a),
        Command::Run(a) => run::run(*a),
        Command::Inspect(a) => inspect::run(a),
        Command::Check(a) => check::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::SsdConnectors(a) => ssd_connectors::run(a),
    }
}
