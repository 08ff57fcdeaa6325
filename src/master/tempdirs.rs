//! The master's temporary directories: one per-run parent `arcc-run-<pid>-*` (mode 0700)
//! under the system's temp dir, and under it one private directory (mode 0700) per unpacked
//! archive.
//!
//! A [`TempTree`] is removed when dropped, even when the archive left read-only directories
//! in it. [`remove_run_dir`] removes the parent with whatever is left in it (the CLI calls it
//! before exiting, also after SIGINT or SIGTERM).

use super::error::{MasterError, Result};
use std::fs::Permissions;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

static RUN_DIR: Mutex<Option<PathBuf>> = Mutex::new(None);

/// The per-run parent directory, created on first use.
pub fn run_dir() -> Result<PathBuf> {
    let mut guard = RUN_DIR.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(p) = guard.as_ref() {
        return Ok(p.clone());
    }
    let tmp = std::env::temp_dir();
    sweep_stale(&tmp);
    let dir = tempfile::Builder::new()
        .prefix(&format!("arcc-run-{}-", std::process::id()))
        .permissions(Permissions::from_mode(0o700))
        .tempdir_in(&tmp)
        .map_err(|e| MasterError::io(&tmp, e))?
        .keep();
    *guard = Some(dir.clone());
    Ok(dir)
}

/// Removes the parents `arcc-run-<pid>-*` in `tmp` left by runs that were killed (SIGKILL, a
/// crash): those whose process no longer exists (no `/proc/<pid>`) and that belong to this
/// user. Nothing else is touched.
pub fn sweep_stale(tmp: &Path) {
    use std::os::unix::fs::MetadataExt;
    let Ok(entries) = std::fs::read_dir(tmp) else {
        return;
    };
    let uid = std::fs::metadata("/proc/self").map(|m| m.uid()).ok();
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let Some(pid) = name
            .strip_prefix("arcc-run-")
            .and_then(|r| r.split('-').next())
            .and_then(|p| p.parse::<u32>().ok())
        else {
            continue;
        };
        let Ok(meta) = std::fs::symlink_metadata(e.path()) else {
            continue;
        };
        let ours = meta.is_dir() && Some(meta.uid()) == uid;
        if ours && !Path::new(&format!("/proc/{pid}")).exists() {
            remove_tree(&e.path());
        }
    }
}

/// Removes the per-run parent directory and everything in it, if it was created.
pub fn remove_run_dir() {
    let mut guard = RUN_DIR.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(p) = guard.take() {
        remove_tree(&p);
    }
}

/// Removes `dir` and its contents, first making every directory in it writable (an archive
/// may unpack read-only ones). Errors are ignored: this runs in destructors.
pub fn remove_tree(dir: &Path) {
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let _ = std::fs::set_permissions(&d, Permissions::from_mode(0o700));
        if let Ok(entries) = std::fs::read_dir(&d) {
            for e in entries.flatten() {
                if e.file_type().is_ok_and(|t| t.is_dir()) {
                    stack.push(e.path());
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// A private directory under the per-run parent, removed on drop.
#[derive(Debug)]
pub struct TempTree {
    path: PathBuf,
}

impl TempTree {
    /// Creates `<run dir>/<prefix>XXXXXX`, mode 0700.
    pub fn new(prefix: &str) -> Result<Self> {
        let parent = run_dir()?;
        let path = tempfile::Builder::new()
            .prefix(prefix)
            .permissions(Permissions::from_mode(0o700))
            .tempdir_in(&parent)
            .map_err(|e| MasterError::io(&parent, e))?
            .keep();
        Ok(Self { path })
    }

    /// The directory.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for TempTree {
    fn drop(&mut self) {
        remove_tree(&self.path);
    }
}
