//! Results: a CSV that `fmpy.util.read_csv` reads (first column `time`, then
//! `component.variable` columns, numbers only: booleans as 0 and 1), written row by row and
//! flushed as it goes so that a failed run keeps every row up to the failure.

use super::error::Result;

/// Where the rows of a run go.
pub trait RowSink {
    /// Called once with the column names (without `time`).
    fn columns(&mut self, names: &[String]) -> Result<()>;
    /// One row at time `t_s`.
    fn row(&mut self, t_s: f64, values: &[f64]) -> Result<()>;
    /// One row whose columns `texts` (column index, text) hold String values; their numbers
    /// in `values` are NaN. By default the texts are dropped.
    fn row_with_text(&mut self, t_s: f64, values: &[f64], texts: &[(usize, String)]) -> Result<()> {
        let _ = texts;
        self.row(t_s, values)
    }
    /// Called at the end of a run, successful or not.
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Discards every row (benchmarks, sweeps with a summary only).
pub struct NoRows;

impl RowSink for NoRows {
    fn columns(&mut self, _: &[String]) -> Result<()> {
        Ok(())
    }
    fn row(&mut self, _: f64, _: &[f64]) -> Result<()> {
        Ok(())
    }
}

/// Keeps every row in memory.
#[derive(Default)]
pub struct Table {
    /// Column names, `time` first.
    pub names: Vec<String>,
    /// Rows, time first.
    pub rows: Vec<Vec<f64>>,
}

impl RowSink for Table {
    fn columns(&mut self, names: &[String]) -> Result<()> {
        self.names = std::iter::once("time".to_string())
            .chain(names.iter().cloned())
            .collect();
        Ok(())
    }
    fn row(&mut self, t_s: f64, values: &[f64]) -> Result<()> {
        self.rows
            .push(std::iter::once(t_s).chain(values.iter().copied()).collect());
        Ok(())
    }
}

pub use super::csv::{Closed, Csv};

/// What a run did.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct Summary {
    /// Accepted macro steps.
    pub steps: u64,
    /// Rejected step attempts (Discard retries and error-control rejections).
    pub rejections: u64,
    /// Loop-solver evaluations.
    pub loop_evaluations: u64,
    /// Final simulation time (s).
    pub end_time_s: f64,
    /// Why the run stopped.
    pub stop_reason: String,
    /// Wall time of the whole run, loading excluded (s).
    pub wall_s: f64,
    /// Wall time spent inside each FMU's calls (s), when profiling.
    pub fmu_s: Vec<(String, f64)>,
    /// With `parallel_auto`: which way the Jacobi steps ran, and the measurement behind it.
    pub jacobi_threads: Option<String>,
}

impl std::fmt::Display for Summary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // To the nanosecond, trailing zeros trimmed: 2893.24, not the accumulated
        // 2893.2400000000002 (the CSV and --json keep every digit).
        let t = format!("{:.9}", self.end_time_s);
        let t = t.trim_end_matches('0').trim_end_matches('.');
        writeln!(f, "stopped at t = {t} s: {}", self.stop_reason)?;
        writeln!(
            f,
            "{} steps, {} rejected, {} loop evaluations, wall time {:.3} s ({:.2} us/step)",
            self.steps,
            self.rejections,
            self.loop_evaluations,
            self.wall_s,
            1e6 * self.wall_s / (self.steps.max(1) as f64)
        )?;
        if let Some(j) = &self.jacobi_threads {
            writeln!(f, "Jacobi: {j}")?;
        }
        for (name, s) in &self.fmu_s {
            writeln!(f, "  {name}: {s:.3} s in FMU calls")?;
        }
        Ok(())
    }
}

/// Sends every row to two sinks (a CSV and an in-memory table for plotting).
pub struct Both<'a>(pub &'a mut dyn RowSink, pub &'a mut dyn RowSink);

impl RowSink for Both<'_> {
    fn columns(&mut self, names: &[String]) -> Result<()> {
        self.0.columns(names)?;
        self.1.columns(names)
    }
    fn row(&mut self, t_s: f64, values: &[f64]) -> Result<()> {
        self.0.row(t_s, values)?;
        self.1.row(t_s, values)
    }
    fn row_with_text(&mut self, t_s: f64, values: &[f64], texts: &[(usize, String)]) -> Result<()> {
        self.0.row_with_text(t_s, values, texts)?;
        self.1.row_with_text(t_s, values, texts)
    }
    fn finish(&mut self) -> Result<()> {
        let a = self.0.finish();
        self.1.finish()?;
        a
    }
}

/// Thins the rows handed to `inner` to one per `interval_s` of simulated time: the first row,
/// then the first row at or after each multiple of the interval, and always the last row of the
/// run (written at `finish`, so a failed run keeps its last good state too). The master still
/// steps at its own macro step; only what is written is thinned.
pub struct Thinned<'a> {
    inner: &'a mut dyn RowSink,
    interval_s: f64,
    next_s: f64,
    pending: Option<PendingRow>,
}

/// A row held back by [`Thinned`]: time, values, and the texts of its String columns.
type PendingRow = (f64, Vec<f64>, Vec<(usize, String)>);

impl<'a> Thinned<'a> {
    /// Thins to one row per `interval_s` (> 0) of simulated time.
    pub fn new(inner: &'a mut dyn RowSink, interval_s: f64) -> Self {
        Self {
            inner,
            interval_s,
            next_s: f64::NEG_INFINITY,
            pending: None,
        }
    }
}

impl RowSink for Thinned<'_> {
    fn columns(&mut self, names: &[String]) -> Result<()> {
        self.inner.columns(names)
    }
    fn row(&mut self, t_s: f64, values: &[f64]) -> Result<()> {
        self.row_with_text(t_s, values, &[])
    }
    fn row_with_text(&mut self, t_s: f64, values: &[f64], texts: &[(usize, String)]) -> Result<()> {
        // A relative slack of 1e-9 interval keeps n*h round-off from skipping a multiple.
        if t_s >= self.next_s - 1e-9 * self.interval_s {
            self.inner.row_with_text(t_s, values, texts)?;
            self.next_s = ((t_s / self.interval_s + 1e-9).floor() + 1.0) * self.interval_s;
            self.pending = None;
        } else {
            match &mut self.pending {
                Some((t, v, x)) => {
                    *t = t_s;
                    v.clear();
                    v.extend_from_slice(values);
                    x.clear();
                    x.extend_from_slice(texts);
                }
                None => self.pending = Some((t_s, values.to_vec(), texts.to_vec())),
            }
        }
        Ok(())
    }
    fn finish(&mut self) -> Result<()> {
        if let Some((t, v, x)) = self.pending.take() {
            self.inner.row_with_text(t, &v, &x)?;
        }
        self.inner.finish()
    }
}

#[cfg(test)]
mod thinning_tests {
    use super::*;

    #[test]
    fn one_row_per_interval_plus_the_last() {
        let mut table = Table::default();
        {
            let mut thin = Thinned::new(&mut table, 1.0);
            thin.columns(&["x".to_string()]).unwrap();
            for k in 0..=25 {
                let t = k as f64 * 0.1; // 0.1 s steps: t is n*h with round-off
                thin.row(t, &[t]).unwrap();
            }
            thin.finish().unwrap();
        }
        let times: Vec<f64> = table.rows.iter().map(|r| r[0]).collect();
        assert_eq!(times.len(), 4, "{times:?}");
        assert!((times[1] - 1.0).abs() < 1e-12 && (times[2] - 2.0).abs() < 1e-12);
        assert!((times[3] - 2.5).abs() < 1e-12);
    }
}
