//! `arcc ssd-connectors FILE.ssd... [--write]`: compare each component's `ssd:Connectors`
//! with its FMU's model description (outputs, and the inputs a connection drives, with kind,
//! type and unit; `master::connectors`), or with `--write` rewrite them in place. Without
//! `--write` it fails when any file differs, so a test or CI can run it. No FMU code runs.

use crate::master::connectors;
use std::path::PathBuf;

/// Arguments of `arcc ssd-connectors`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The `.ssd` files (an `.ssp` can be checked, not written).
    #[arg(required = true)]
    pub systems: Vec<PathBuf>,
    /// Rewrite each file's `ssd:Connectors` (everything else in the file stays as it is).
    #[arg(long)]
    pub write: bool,
}

/// Runs `arcc ssd-connectors`.
pub fn run(a: Args) -> anyhow::Result<()> {
    let mut stale = Vec::new();
    for path in &a.systems {
        if a.write {
            let (text, diffs) = connectors::refresh(path)?;
            if diffs.is_empty() {
                println!("{}: connectors up to date", path.display());
            } else {
                crate::outfile::write(path, text.as_bytes())
                    .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
                println!(
                    "{}: {} connector declarations rewritten",
                    path.display(),
                    diffs.len()
                );
            }
            continue;
        }
        let diffs = connectors::check(path)?;
        if diffs.is_empty() {
            println!("{}: connectors agree with the FMUs", path.display());
        } else {
            for d in &diffs {
                println!("{}: {d}", path.display());
            }
            stale.push(path.display().to_string());
        }
    }
    if !stale.is_empty() {
        anyhow::bail!(
            "the connectors of {} differ from the FMUs; `arcc ssd-connectors --write {}` rewrites them",
            stale.join(", "),
            stale.join(" ")
        );
    }
    Ok(())
}
