//! Inputs driven from a CSV file (`arcc run --input FILE.csv`), in fmpy's and the FMI
//! cross-check's format: a header `time,name,...` (names `component.variable`, or a bare
//! `variable` when exactly one component has an input of that name; RFC 4180 quotes allowed),
//! then one row per time, times non-decreasing (a repeated time is a jump: the later row
//! holds from that time on).
//!
//! Before initialization and before every step from `t`, each named input is set to its
//! value at `t`: linear interpolation between the rows for a continuous Real, the last row at
//! or before `t` for a discrete one (an Integer, a Boolean, or a Real with variability
//! `discrete`), as fmpy's `Input.apply(after_event=True)`. Before the first row the first
//! value holds, after the last row the last. Unlike fmpy, the master adds no communication
//! points at the file's jumps: they take effect at the next point.

use super::description::{Causality, VarKind};
use super::error::{MasterError, Result};
use super::instance::Instance;
use super::system::{VarRef, Wiring};
use std::path::{Path, PathBuf};

/// One driven input.
#[derive(Clone, Debug)]
struct Column {
    var: VarRef,
    vr: u32,
    kind: VarKind,
    discrete: bool,
    values: Vec<f64>,
}

/// An input file, its columns resolved to the system's inputs.
#[derive(Clone, Debug)]
pub struct InputFile {
    path: PathBuf,
    times: Vec<f64>,
    columns: Vec<Column>,
}

fn bad(path: &Path, reason: String) -> MasterError {
    MasterError::System {
        path: path.to_path_buf(),
        reason,
    }
}

/// The fields of one CSV line (RFC 4180: a quoted field may hold commas and doubled quotes).
fn fields(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted, mut chars) =
        (Vec::new(), String::new(), false, line.chars().peekable());
    while let Some(ch) = chars.next() {
        match ch {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut cur)),
            _ => cur.push(ch),
        }
    }
    out.push(cur);
    out.into_iter().map(|f| f.trim().to_string()).collect()
}

/// The input of `w` that header field `name` names.
fn resolve(w: &Wiring, path: &Path, name: &str) -> Result<VarRef> {
    if let Some(r) = w.lookup(name) {
        return Ok(r);
    }
    let found: Vec<VarRef> = w
        .components
        .iter()
        .enumerate()
        .filter_map(|(comp, c)| {
            let (var, v) = c.fmu.description.variable(name)?;
            (v.causality == Causality::Input).then_some(VarRef { comp, var })
        })
        .collect();
    match found.as_slice() {
        [r] => Ok(*r),
        [] => Err(bad(
            path,
            format!("column `{name}`: no variable of that name in the system"),
        )),
        many => Err(bad(
            path,
            format!(
                "column `{name}`: ambiguous, an input of {}; write component.variable",
                many.iter()
                    .map(|r| w.components[r.comp].name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
    }
}

fn number(path: &Path, line: usize, name: &str, text: &str) -> Result<f64> {
    let v = match text {
        "true" => 1.0,
        "false" => 0.0,
        t => t.parse::<f64>().map_err(|_| {
            bad(
                path,
                format!("line {line}, column `{name}`: `{t}` is not a number"),
            )
        })?,
    };
    if !v.is_finite() {
        return Err(bad(
            path,
            format!("line {line}, column `{name}`: {v} is not a finite number"),
        ));
    }
    Ok(v)
}

impl InputFile {
    /// Reads `path` and resolves its columns against `w`: each must name an input that no
    /// connection drives, of type Real, Integer, Enumeration or Boolean.
    pub fn read(path: &Path, w: &Wiring) -> Result<Self> {
        let text = super::limits::read_text(path)?;
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines.next().ok_or_else(|| {
            bad(
                path,
                "the file is empty (expected a header `time,...`)".into(),
            )
        })?;
        let header = fields(header);
        if !header[0].eq_ignore_ascii_case("time") {
            return Err(bad(
                path,
                format!("the first column is `{}`, expected `time`", header[0]),
            ));
        }
        let mut columns = Vec::new();
        for name in &header[1..] {
            let var = resolve(w, path, name)?;
            let v = w.variable(var);
            let full = w.name(var);
            if v.causality != Causality::Input {
                return Err(bad(
                    path,
                    format!(
                        "column `{name}`: {full} is a {:?}, not an input",
                        v.causality
                    ),
                ));
            }
            if v.kind == VarKind::String {
                return Err(bad(
                    path,
                    format!("column `{name}`: {full} is a String input, which a CSV of numbers cannot drive"),
                ));
            }
            if w.links.iter().any(|l| l.to == var) {
                return Err(bad(
                    path,
                    format!("column `{name}`: {full} is already driven by a connection"),
                ));
            }
            columns.push(Column {
                var,
                vr: v.vr,
                kind: v.kind,
                discrete: v.kind != VarKind::Real || v.variability == "discrete",
                values: Vec::new(),
            });
        }
        let mut times = Vec::new();
        for (i, line) in lines {
            let f = fields(line);
            if f.len() != header.len() {
                return Err(bad(
                    path,
                    format!(
                        "line {}: {} fields, the header has {}",
                        i + 1,
                        f.len(),
                        header.len()
                    ),
                ));
            }
            let t = number(path, i + 1, "time", &f[0])?;
            if times.last().is_some_and(|&last| t < last) {
                return Err(bad(
                    path,
                    format!("line {}: time {t} s is before the previous row's", i + 1),
                ));
            }
            times.push(t);
            for ((c, text), name) in columns.iter_mut().zip(&f[1..]).zip(&header[1..]) {
                c.values.push(number(path, i + 1, name, text)?);
            }
        }
        if times.is_empty() {
            return Err(bad(path, "no rows after the header".into()));
        }
        Ok(Self {
            path: path.to_path_buf(),
            times,
            columns,
        })
    }

    /// The inputs the file drives.
    pub fn variables(&self) -> Vec<VarRef> {
        self.columns.iter().map(|c| c.var).collect()
    }

    /// The value of column `k` at `t_s` (see the module doc).
    fn value_at(&self, k: usize, t_s: f64) -> f64 {
        let (t, c) = (&self.times, &self.columns[k]);
        // The first row after t: rows at t itself count as before (after the jump).
        let after = t.partition_point(|&x| x <= t_s);
        if after == 0 {
            return c.values[0];
        }
        if after == t.len() || c.discrete {
            return c.values[after - 1];
        }
        let (t0, t1) = (t[after - 1], t[after]);
        let (v0, v1) = (c.values[after - 1], c.values[after]);
        v0 + (v1 - v0) * (t_s - t0) / (t1 - t0)
    }

    /// Sets every driven input of the components `inst` to its value at `t_s`.
    pub fn apply(&self, inst: &mut [Instance], t_s: f64) -> Result<()> {
        for k in 0..self.columns.len() {
            let c = &self.columns[k];
            let v = self.value_at(k, t_s);
            let i = &mut inst[c.var.comp];
            match c.kind {
                VarKind::Real => i.set_real(&[c.vr], &[v])?,
                VarKind::Integer | VarKind::Enumeration => {
                    i.set_integer(&[c.vr], &[v.round() as i32])?
                }
                VarKind::Boolean => i.set_boolean(&[c.vr], &[(v != 0.0) as i32])?,
                VarKind::String => {}
            }
        }
        Ok(())
    }

    /// The file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}
