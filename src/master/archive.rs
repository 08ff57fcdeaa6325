//! Unpacking an `.fmu` or `.ssp` that is not trusted: the members asked for only, within the
//! bounds of [`super::limits`], with every header checked before a byte is written.
//!
//! Refused, before anything is unpacked: more entries than the limit, a name that is absolute
//! or leaves the directory (`../x`), and central-directory entries whose data overlap (several
//! entries aliasing one, the classic zip bomb). While unpacking, the bytes actually written are
//! counted (the sizes the headers declare are not trusted) and the total is capped. A symbolic
//! link is unpacked only if it names a sibling (`libfoo.so -> libfoo.so.1`: no `/`, not `.`
//! or `..`), and only after every file, so that nothing is written through it.

use super::error::{MasterError, Result};
use super::limits::{self, archive_limits};
use std::fs::File;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// An archive opened and checked, its members not yet unpacked.
pub struct Archive {
    path: PathBuf,
    zip: zip::ZipArchive<File>,
    unpacked_bytes: u64,
}

fn corrupt(path: &Path, reason: impl std::fmt::Display) -> MasterError {
    MasterError::CorruptZip {
        path: path.to_path_buf(),
        reason: reason.to_string(),
    }
}

fn refused(path: &Path, reason: String) -> MasterError {
    MasterError::Unsupported {
        path: path.to_path_buf(),
        reason,
    }
}

impl Archive {
    /// Opens the archive `path` and checks its central directory.
    pub fn open(path: &Path) -> Result<Self> {
        limits::check_regular(path)?;
        let file = File::open(path).map_err(|e| MasterError::io(path, e))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| corrupt(path, e))?;
        let max_entries = archive_limits().max_entries;
        if zip.len() as u64 > max_entries {
            return Err(refused(
                path,
                format!(
                    "the archive has {} entries, more than the limit of {max_entries} \
                     (raise it with --max-archive-entries)",
                    zip.len()
                ),
            ));
        }
        let mut spans = Vec::with_capacity(zip.len());
        for i in 0..zip.len() {
            let f = zip.by_index_raw(i).map_err(|e| corrupt(path, e))?;
            let name = f.name().map_err(|e| corrupt(path, e))?.into_owned();
            if f.enclosed_name().is_none() {
                return Err(refused(
                    path,
                    format!("entry `{name}` would be unpacked outside the archive's directory"),
                ));
            }
            // A local header is at least 30 bytes, followed by the compressed data.
            spans.push((
                f.header_start(),
                f.header_start() + 30 + f.compressed_size(),
                name,
            ));
        }
        spans.sort();
        for w in spans.windows(2) {
            if w[1].0 < w[0].1 {
                return Err(corrupt(
                    path,
                    format!(
                        "entries `{}` and `{}` overlap in the archive (aliased entries are refused)",
                        w[0].2, w[1].2
                    ),
                ));
            }
        }
        Ok(Self {
            path: path.to_path_buf(),
            zip,
            unpacked_bytes: 0,
        })
    }

    /// Whether the archive has a member called `name`.
    pub fn has(&self, name: &str) -> bool {
        self.zip.index_for_name(name).is_some()
    }

    /// The names of the members.
    pub fn names(&self) -> Vec<String> {
        self.zip
            .file_names()
            .filter_map(|n| n.ok().map(|n| n.into_owned()))
            .collect()
    }

    /// The text of the member `name`, read with the text cap; `None` if there is none.
    /// `shown` names it in messages.
    pub fn read_text(&mut self, name: &str, shown: &Path) -> Result<Option<String>> {
        let Some(i) = self.zip.index_for_name(name) else {
            return Ok(None);
        };
        let f = self.zip.by_index(i).map_err(|e| corrupt(&self.path, e))?;
        let bytes = limits::read_capped(f, shown, limits::MAX_TEXT_BYTES).map_err(|e| match e {
            MasterError::Io { cause, .. } => corrupt(&self.path, cause),
            other => other,
        })?;
        limits::utf8(bytes, shown).map(Some)
    }

    fn too_big(path: &Path, max: u64) -> MasterError {
        refused(
            path,
            format!(
                "its members would unpack to more than {} MiB, the limit \
                 (raise it with --max-unpacked-mib)",
                max >> 20
            ),
        )
    }

    /// Unpacks into `dir` every member whose name `wanted` accepts, within the size limit.
    pub fn unpack(&mut self, dir: &Path, wanted: impl Fn(&str) -> bool) -> Result<()> {
        let max = archive_limits().max_unpacked_bytes;
        // What the headers declare is checked first, so that an honest bomb is refused
        // before a byte is written; what is written is counted too, for a lying one.
        let mut declared = 0u64;
        for i in 0..self.zip.len() {
            let f = self
                .zip
                .by_index_raw(i)
                .map_err(|e| corrupt(&self.path, e))?;
            if f.name().is_ok_and(|n| wanted(&n)) {
                declared = declared.saturating_add(f.size());
            }
        }
        if declared.saturating_add(self.unpacked_bytes) > max {
            return Err(Self::too_big(&self.path, max));
        }
        let mut links = Vec::new();
        for i in 0..self.zip.len() {
            let mut f = self.zip.by_index(i).map_err(|e| corrupt(&self.path, e))?;
            let name = f.name().map_err(|e| corrupt(&self.path, e))?.into_owned();
            if !wanted(&name) {
                continue;
            }
            let Some(rel) = f.enclosed_name() else {
                continue; // refused by `open`
            };
            let out = dir.join(rel);
            if f.is_symlink() {
                let target = limits::read_capped(&mut f, &self.path, 255)?;
                let target = String::from_utf8(target).unwrap_or_default();
                let sibling = !target.is_empty()
                    && !target.contains('/')
                    && target != "."
                    && target != ".."
                    && !target.contains('\0');
                if !sibling {
                    return Err(refused(
                        &self.path,
                        format!(
                            "entry `{name}` is a symbolic link to `{target}`: only links to a \
                             file beside them are unpacked"
                        ),
                    ));
                }
                links.push((target, out));
                continue;
            }
            if f.is_dir() {
                std::fs::create_dir_all(&out).map_err(|e| MasterError::io(&out, e))?;
                continue;
            }
            if let Some(parent) = out.parent() {
                std::fs::create_dir_all(parent).map_err(|e| MasterError::io(parent, e))?;
            }
            let mode = f.unix_mode().unwrap_or(0o644) & 0o755 | 0o600;
            let mut file = {
                use std::os::unix::fs::OpenOptionsExt;
                std::fs::OpenOptions::new()
                    .write(true)
                    .create_new(true)
                    .mode(mode)
                    .open(&out)
                    .map_err(|e| MasterError::io(&out, e))?
            };
            let left = max.saturating_sub(self.unpacked_bytes);
            let mut buf = [0u8; 64 * 1024];
            let mut limited = (&mut f).take(left + 1);
            loop {
                let n = limited.read(&mut buf).map_err(|e| corrupt(&self.path, e))?;
                if n == 0 {
                    break;
                }
                self.unpacked_bytes += n as u64;
                if self.unpacked_bytes > max {
                    return Err(Self::too_big(&self.path, max));
                }
                file.write_all(&buf[..n])
                    .map_err(|e| MasterError::io(&out, e))?;
            }
        }
        for (target, out) in links {
            if let Some(parent) = out.parent() {
                std::fs::create_dir_all(parent).map_err(|e| MasterError::io(parent, e))?;
            }
            std::os::unix::fs::symlink(&target, &out).map_err(|e| MasterError::io(&out, e))?;
        }
        Ok(())
    }
}
