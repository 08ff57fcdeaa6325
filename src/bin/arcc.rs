//! The `arcc` command line: calculators, FMU tools and the co-simulation master.

use clap::Parser;

fn main() -> std::process::ExitCode {
    let cli = arcc::cli::Cli::parse();
    match arcc::cli::run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
