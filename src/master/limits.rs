//! The bounds on what the master reads from files it does not trust (archives, system files,
//! model descriptions), and the size-capped reading of a text file.
//!
//! Every bound is checked before the memory or the disk it protects is used. The defaults
//! suit every FMU and system we know of by a wide margin; `arcc run`, `check` and `sweep`
//! raise the archive bounds with `--max-unpacked-mib` and `--max-archive-entries`.

use super::error::{MasterError, Result};
use std::io::Read;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// The deepest element nesting an XML file may have (the SSP and FMI schemas need about 10).
pub const MAX_XML_DEPTH: usize = 256;
/// The deepest nesting of `<System>` elements in an `.ssd`.
pub const MAX_SYSTEM_DEPTH: usize = 32;
/// The largest text file read (`modelDescription.xml`, `.ssd`, `.ssv`, `.ssm`), in bytes.
pub const MAX_TEXT_BYTES: u64 = 64 << 20;
/// The default total of the bytes unpacked from one archive.
pub const DEFAULT_MAX_UNPACKED_BYTES: u64 = 1 << 30;
/// The default number of entries an archive may have.
pub const DEFAULT_MAX_ENTRIES: u64 = 10_000;

static MAX_UNPACKED_BYTES: AtomicU64 = AtomicU64::new(DEFAULT_MAX_UNPACKED_BYTES);
static MAX_ENTRIES: AtomicU64 = AtomicU64::new(DEFAULT_MAX_ENTRIES);

/// The archive bounds in force.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArchiveLimits {
    /// The total of the bytes unpacked from one archive.
    pub max_unpacked_bytes: u64,
    /// The number of entries an archive may have.
    pub max_entries: u64,
}

/// The archive bounds for the rest of the process (the CLI sets them from its flags).
pub fn set_archive_limits(l: ArchiveLimits) {
    MAX_UNPACKED_BYTES.store(l.max_unpacked_bytes, Ordering::Relaxed);
    MAX_ENTRIES.store(l.max_entries, Ordering::Relaxed);
}

/// The archive bounds in force (the defaults unless [`set_archive_limits`] changed them).
pub fn archive_limits() -> ArchiveLimits {
    ArchiveLimits {
        max_unpacked_bytes: MAX_UNPACKED_BYTES.load(Ordering::Relaxed),
        max_entries: MAX_ENTRIES.load(Ordering::Relaxed),
    }
}

/// Why a file is not read: `None` for a regular file.
fn not_regular(meta: &std::fs::Metadata) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    Some(if t.is_file() {
        return None;
    } else if t.is_dir() {
        "a directory"
    } else if t.is_char_device() || t.is_block_device() {
        "a device"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    })
}

/// Refuses `path` unless it is a regular file (after following links): a device such as
/// `/dev/zero` would be read forever, and opening a FIFO blocks.
pub fn check_regular(path: &Path) -> Result<()> {
    let meta = std::fs::metadata(path).map_err(|e| MasterError::io(path, e))?;
    match not_regular(&meta) {
        None => Ok(()),
        Some(kind) => Err(MasterError::Unsupported {
            path: path.to_path_buf(),
            reason: format!("is {kind}, not a regular file: refused"),
        }),
    }
}

/// Reads at most `max` bytes from `r`; more is an error naming `path`.
pub fn read_capped(mut r: impl Read, path: &Path, max: u64) -> Result<Vec<u8>> {
    let mut buf = Vec::new();
    r.by_ref()
        .take(max + 1)
        .read_to_end(&mut buf)
        .map_err(|e| MasterError::io(path, e))?;
    if buf.len() as u64 > max {
        return Err(MasterError::Unsupported {
            path: path.to_path_buf(),
            reason: format!(
                "larger than {} MiB, the limit for a text file the master reads",
                max >> 20
            ),
        });
    }
    Ok(buf)
}

/// The text of a UTF-8 file `shown` given its bytes; a file in another encoding is a
/// [`MasterError::MalformedXml`] that says so.
pub fn utf8(bytes: Vec<u8>, shown: &Path) -> Result<String> {
    String::from_utf8(bytes).map_err(|e| MasterError::MalformedXml {
        path: shown.to_path_buf(),
        reason: format!(
            "not UTF-8 text (invalid byte at offset {}): the master reads UTF-8 XML only",
            e.utf8_error().valid_up_to()
        ),
    })
}

/// Reads the regular file `path` as UTF-8 text of at most [`MAX_TEXT_BYTES`].
pub fn read_text(path: &Path) -> Result<String> {
    check_regular(path)?;
    let file = std::fs::File::open(path).map_err(|e| MasterError::io(path, e))?;
    let meta = file.metadata().map_err(|e| MasterError::io(path, e))?;
    if let Some(kind) = not_regular(&meta) {
        return Err(MasterError::Unsupported {
            path: path.to_path_buf(),
            reason: format!("is {kind}, not a regular file: refused"),
        });
    }
    utf8(read_capped(file, path, MAX_TEXT_BYTES)?, path)
}
