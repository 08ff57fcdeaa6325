//! The one way the project writes a file a user named: to a temporary sibling, renamed into
//! place once it is complete.
//!
//! Nothing that existed before is removed or truncated, except the destination itself, and only
//! when a complete new file replaces it. A file that is dropped without [`OutFile::commit`]
//! (a run that failed before its first row, a panic) takes only its temporary sibling with it.
//! After a crash that skips the destructors (SIGKILL, abort) the rows written so far are in the
//! sibling `.<name>.<random>.partial`, beside the destination.
//!
//! A destination that is not a regular file (a directory, a device such as `/dev/null`, a FIFO
//! or a socket) is refused: renaming over it would replace it. A symbolic link is followed, and
//! its target is the file replaced, so the link stays a link. The new file gets the permissions
//! of the file it replaces, or the usual `0666` less the umask.

use std::fs;
use std::io::{self, Seek, SeekFrom, Write};
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::{Path, PathBuf};

/// A file being written beside its destination.
pub struct OutFile {
    tmp: tempfile::NamedTempFile,
    dest: PathBuf,
}

/// The path a file named `path` is written to: `path` itself, or the target of the symbolic
/// link `path`. Fails, with a message that says why, for an existing path that is not a
/// regular file and for a link to a missing file.
pub fn destination(path: &Path) -> io::Result<PathBuf> {
    let meta = match fs::symlink_metadata(path) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(path.to_path_buf()),
        other => other?,
    };
    if meta.file_type().is_symlink() {
        let target = fs::canonicalize(path)
            .map_err(|_| refused("is a symbolic link to a missing file; name the file itself"))?;
        let target_meta = fs::metadata(&target)?;
        check_regular(&target_meta)?;
        return Ok(target);
    }
    check_regular(&meta)?;
    Ok(path.to_path_buf())
}

fn refused(reason: &str) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, reason.to_string())
}

fn check_regular(meta: &fs::Metadata) -> io::Result<()> {
    let t = meta.file_type();
    let kind = if t.is_file() {
        return Ok(());
    } else if t.is_dir() {
        "a directory"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    };
    Err(refused(&format!(
        "is {kind}, not a regular file: name a file to write (or - for standard output where \
         the command offers it)"
    )))
}

impl OutFile {
    /// Starts writing `path` (see [`destination`] for what is refused). The destination is
    /// untouched until [`OutFile::commit`].
    pub fn create(path: &Path) -> io::Result<Self> {
        let dest = destination(path)?;
        let dir = dest
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let name = dest
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = tempfile::Builder::new()
            .prefix(&format!(".{name}."))
            .suffix(".partial")
            .permissions(fs::Permissions::from_mode(0o666))
            .tempfile_in(dir)?;
        if let Ok(old) = fs::metadata(&dest) {
            tmp.as_file().set_permissions(old.permissions())?;
        }
        Ok(Self { tmp, dest })
    }

    /// Where the bytes go until the commit (a sibling of the destination).
    pub fn partial_path(&self) -> &Path {
        self.tmp.path()
    }

    /// The file that the commit replaces or creates.
    pub fn destination(&self) -> &Path {
        &self.dest
    }

    /// Renames the complete file into place.
    pub fn commit(self) -> io::Result<()> {
        self.tmp.as_file().sync_data()?;
        self.tmp.persist(&self.dest).map(drop).map_err(|e| e.error)
    }

    /// Cuts the file being written back to its first `len` bytes (after a failed write, to
    /// keep whole lines only).
    pub fn truncate(&mut self, len: u64) -> io::Result<()> {
        self.tmp.as_file().set_len(len)?;
        self.tmp.as_file_mut().seek(SeekFrom::Start(len)).map(drop)
    }
}

impl Write for OutFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.tmp.write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.tmp.flush()
    }
}

impl Seek for OutFile {
    fn seek(&mut self, pos: SeekFrom) -> io::Result<u64> {
        self.tmp.seek(pos)
    }
}

/// Writes `bytes` to `path` through an [`OutFile`].
pub fn write(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut f = OutFile::create(path)?;
    f.write_all(bytes)?;
    f.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prop_a_dropped_file_leaves_the_old_one_and_no_sibling() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("r.csv");
        fs::write(&p, "old\n").unwrap();
        let mut f = OutFile::create(&p).unwrap();
        f.write_all(b"new\n").unwrap();
        assert_eq!(fs::read_to_string(&p).unwrap(), "old\n");
        drop(f);
        assert_eq!(fs::read_to_string(&p).unwrap(), "old\n");
        assert_eq!(fs::read_dir(d.path()).unwrap().count(), 1);
    }

    #[test]
    fn prop_a_commit_replaces_the_file_keeping_its_mode_and_a_link_stays_a_link() {
        let d = tempfile::tempdir().unwrap();
        let target = d.path().join("t.csv");
        fs::write(&target, "old\n").unwrap();
        fs::set_permissions(&target, fs::Permissions::from_mode(0o640)).unwrap();
        let link = d.path().join("l.csv");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        write(&link, b"new\n").unwrap();
        assert!(fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(fs::read_to_string(&target).unwrap(), "new\n");
        let mode = fs::metadata(&target).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
    }

    #[test]
    fn prop_non_regular_destinations_are_refused() {
        let d = tempfile::tempdir().unwrap();
        let e = OutFile::create(d.path()).err().unwrap().to_string();
        assert!(e.contains("is a directory"), "{e}");
        let e = OutFile::create(Path::new("/dev/null"))
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("is a character device"), "{e}");
        let dangling = d.path().join("dangling");
        std::os::unix::fs::symlink(d.path().join("missing"), &dangling).unwrap();
        let e = OutFile::create(&dangling).err().unwrap().to_string();
        assert!(e.contains("symbolic link to a missing file"), "{e}");
    }
}
