//! SIGINT and SIGTERM: the first asks the run to stop after the current step (the CSV is
//! flushed and kept, the instances freed, the temporary directories removed on the way out);
//! a second one removes the temporary directories and exits at once with status 130.

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// The stop reason of a run that a signal stopped.
pub const STOP_REASON: &str = "interrupted by SIGINT or SIGTERM";

/// Installs the handler (once per process; later calls do nothing).
pub fn install() {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        let r = ctrlc::set_handler(|| {
            if REQUESTED.swap(true, Ordering::SeqCst) {
                super::tempdirs::remove_run_dir();
                std::process::exit(130);
            }
        });
        if let Err(e) = r {
            eprintln!("warning: no SIGINT/SIGTERM handler: {e}");
        }
    });
}

/// Whether a signal asked the run to stop.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}
