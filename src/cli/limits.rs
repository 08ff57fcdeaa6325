//! The archive bounds as command-line flags, shared by `run`, `check` and `sweep`.

use crate::master::limits::{self, ArchiveLimits};

/// Flags that raise (or lower) the bounds on unpacking an `.fmu` or `.ssp`.
#[derive(Debug, clap::Args)]
pub struct LimitArgs {
    /// The most an archive may unpack, in MiB (its members actually needed, counted as
    /// written; raise it for genuinely large FMUs).
    #[arg(long, value_name = "MIB", default_value_t = limits::DEFAULT_MAX_UNPACKED_BYTES >> 20)]
    pub max_unpacked_mib: u64,
    /// The most entries an archive may have.
    #[arg(long, value_name = "N", default_value_t = limits::DEFAULT_MAX_ENTRIES)]
    pub max_archive_entries: u64,
}

impl LimitArgs {
    /// Puts these bounds in force for the rest of the process.
    pub fn apply(&self) {
        limits::set_archive_limits(ArchiveLimits {
            max_unpacked_bytes: self.max_unpacked_mib.saturating_mul(1 << 20),
            max_entries: self.max_archive_entries,
        });
    }
}
