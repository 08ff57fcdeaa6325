//! The CSV file of a run, written so that a fault never leaves a half row: rows are
//! collected whole in memory and handed to the file at least every 100 ms of wall time, and
//! at once after a step that took longer than that (so rows are on disk before a slow step
//! that may hang or crash). A write that fails (a full disk) cuts the file back to the last
//! whole row, and the count reported is the rows the file holds.

use super::error::{MasterError, Result};
use super::results::RowSink;
use crate::outfile::OutFile;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// How long rows may wait in memory before they are written.
pub const FLUSH_EVERY: Duration = Duration::from_millis(100);

/// Where a [`Csv`] writes: a file (through [`OutFile`]) or standard output.
enum Sink {
    File(OutFile),
    Stdout(std::io::Stdout),
}

/// Writes a CSV file, flushing at least every [`FLUSH_EVERY`] and at the end.
///
/// The file is written beside its destination and renamed into place by [`Csv::close`] (or
/// when the `Csv` is dropped) if it holds at least one row; a run that wrote no row leaves
/// the destination as it was (see [`crate::outfile`]). The path `-` writes to standard output.
pub struct Csv {
    path: PathBuf,
    out: Option<Sink>,
    pending: Vec<u8>,
    /// Where each pending row ends in `pending`.
    pending_ends: Vec<usize>,
    written_bytes: u64,
    rows: usize,
    last_flush: Instant,
    last_row: Instant,
    line: String,
}

/// What [`Csv::close`] did with the file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Closed {
    /// The rows are in the destination (or were written to standard output).
    Kept {
        /// Data rows written (the header not counted).
        rows: usize,
    },
    /// No row was written: the destination was left as it was.
    Discarded,
}

impl Csv {
    /// Starts writing `path`: a regular file (created or, once complete, replaced) or `-` for
    /// standard output. Refuses a directory, a device, a FIFO or a socket.
    pub fn create(path: &Path) -> Result<Self> {
        let sink = if path == Path::new("-") {
            Sink::Stdout(std::io::stdout())
        } else {
            Sink::File(OutFile::create(path).map_err(|e| MasterError::io(path, e))?)
        };
        let now = Instant::now();
        Ok(Self {
            path: path.to_path_buf(),
            out: Some(sink),
            pending: Vec::with_capacity(64 * 1024),
            pending_ends: Vec::new(),
            written_bytes: 0,
            rows: 0,
            last_flush: now,
            last_row: now,
            line: String::new(),
        })
    }

    /// How many data rows are in the file (the header not counted).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Flushes and renames the file into place if it holds a row; otherwise removes the
    /// temporary file and leaves the destination untouched.
    pub fn close(mut self) -> Result<Closed> {
        self.close_inner()
    }

    fn close_inner(&mut self) -> Result<Closed> {
        let flushed = self.flush_pending();
        let Some(sink) = self.out.take() else {
            return Ok(Closed::Discarded);
        };
        let closed = match sink {
            Sink::Stdout(_) => Closed::Kept { rows: self.rows },
            Sink::File(f) if self.rows > 0 => {
                f.commit().map_err(|e| MasterError::io(&self.path, e))?;
                Closed::Kept { rows: self.rows }
            }
            Sink::File(_) => Closed::Discarded,
        };
        flushed.map(|()| closed)
    }

    /// Writes the pending rows. On a failed write the file is cut back to the last whole row
    /// that reached it, the rows up to there stay counted, and the rest are dropped.
    fn flush_pending(&mut self) -> Result<()> {
        self.last_flush = Instant::now();
        if self.pending.is_empty() {
            return Ok(());
        }
        let mut done = 0;
        let r = match self.out.as_mut() {
            Some(Sink::File(f)) => write_counted(f, &self.pending, &mut done),
            Some(Sink::Stdout(s)) => write_counted(s, &self.pending, &mut done),
            None => Ok(()),
        };
        let ends = std::mem::take(&mut self.pending_ends);
        self.pending.clear();
        match r {
            Ok(()) => {
                self.written_bytes += done as u64;
                self.rows += ends.len();
                Ok(())
            }
            Err(e) => {
                // The header is pending alone before the first row, and is whole or lost.
                let whole = ends.iter().take_while(|&&end| end <= done).count();
                let kept = if whole > 0 { ends[whole - 1] } else { 0 };
                self.written_bytes += kept as u64;
                self.rows += whole;
                if let Some(Sink::File(f)) = self.out.as_mut() {
                    let _ = f.truncate(self.written_bytes);
                }
                Err(MasterError::io(
                    &self.path,
                    std::io::Error::new(
                        e.kind(),
                        format!(
                            "{e} (the file was cut back to its last whole row; {} rows kept)",
                            self.rows
                        ),
                    ),
                ))
            }
        }
    }
}

/// Writes `buf` to `w`, counting in `done` the bytes that were written even if it fails.
fn write_counted(w: &mut impl Write, buf: &[u8], done: &mut usize) -> std::io::Result<()> {
    while *done < buf.len() {
        match w.write(&buf[*done..]) {
            Ok(0) => return Err(std::io::ErrorKind::WriteZero.into()),
            Ok(n) => *done += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    w.flush()
}

impl Drop for Csv {
    /// Keeps the rows written so far, as [`Csv::close`] does (errors cannot be reported here).
    fn drop(&mut self) {
        let _ = self.close_inner();
    }
}

/// A field as RFC 4180 writes it: in double quotes, with its quotes doubled, when it holds a
/// comma, a quote or a line break (`A[1,1]` becomes `"A[1,1]"`); otherwise as it is.
pub fn quoted(field: &str) -> std::borrow::Cow<'_, str> {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\"")).into()
    } else {
        field.into()
    }
}

/// Splits a comma-separated list of variable names, keeping the commas inside brackets
/// (`a.A[1,1],a.y` is two names) and inside double quotes (`"a.x,y"`, quotes removed).
pub fn split_names(list: &str) -> Vec<String> {
    let (mut out, mut cur, mut depth, mut quoted) = (Vec::new(), String::new(), 0i32, false);
    for ch in list.chars() {
        match ch {
            '"' => quoted = !quoted,
            '[' if !quoted => {
                depth += 1;
                cur.push(ch);
            }
            ']' if !quoted => {
                depth -= 1;
                cur.push(ch);
            }
            ',' if !quoted && depth <= 0 => out.push(std::mem::take(&mut cur)),
            _ => cur.push(ch),
        }
    }
    out.push(cur);
    out.into_iter()
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

impl RowSink for Csv {
    fn columns(&mut self, names: &[String]) -> Result<()> {
        self.pending.extend_from_slice(b"time");
        for n in names {
            self.pending.push(b',');
            self.pending.extend_from_slice(quoted(n).as_bytes());
        }
        self.pending.push(b'\n');
        self.flush_pending()
    }

    fn row(&mut self, t_s: f64, values: &[f64]) -> Result<()> {
        self.row_with_text(t_s, values, &[])
    }

    fn row_with_text(&mut self, t_s: f64, values: &[f64], texts: &[(usize, String)]) -> Result<()> {
        use std::fmt::Write as _;
        self.line.clear();
        // `{:?}` is the shortest text that reads back to the same f64.
        let _ = write!(self.line, "{t_s:?}");
        for (k, v) in values.iter().enumerate() {
            match texts.iter().find(|(c, _)| *c == k) {
                // A String value, always in quotes (so "1.5" stays a text), quotes doubled.
                Some((_, s)) => {
                    let _ = write!(self.line, ",\"{}\"", s.replace('"', "\"\""));
                }
                None => {
                    let _ = write!(self.line, ",{v:?}");
                }
            }
        }
        self.line.push('\n');
        self.pending.extend_from_slice(self.line.as_bytes());
        self.pending_ends.push(self.pending.len());
        let now = Instant::now();
        let slow_step = now - self.last_row >= FLUSH_EVERY;
        self.last_row = now;
        if slow_step || now - self.last_flush >= FLUSH_EVERY {
            self.flush_pending()?;
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        self.flush_pending()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_with_commas_or_quotes_are_quoted_and_split_back() {
        assert_eq!(quoted("a.y"), "a.y");
        assert_eq!(quoted("a.A[1,1]"), "\"a.A[1,1]\"");
        assert_eq!(quoted("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(split_names("a.A[1,1],a.y"), ["a.A[1,1]", "a.y"]);
        assert_eq!(split_names("\"a.x,y\", b.z"), ["a.x,y", "b.z"]);
    }
}
