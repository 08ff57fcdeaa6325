//! Plots chosen variables of a run against time to an SVG file with plotters.

use super::error::{MasterError, Result};
use super::results::Table;
use plotters::prelude::*;
use std::path::Path;

/// Draws `vars` (column names of `table`) against time into `out` (SVG), one panel each.
pub fn plot_svg(table: &Table, vars: &[String], out: &Path) -> Result<()> {
    let cols: Vec<usize> = vars
        .iter()
        .map(|v| {
            table.names.iter().position(|n| n == v).ok_or_else(|| {
                MasterError::Setting(format!("cannot plot `{v}`: it is not a recorded column"))
            })
        })
        .collect::<Result<_>>()?;
    if cols.is_empty() || table.rows.is_empty() {
        return Err(MasterError::Setting("nothing to plot".into()));
    }
    let err = |e: &dyn std::fmt::Display| {
        MasterError::Setting(format!("{}: plotting failed: {e}", out.display()))
    };
    let height = 260 * cols.len() as u32;
    let root = SVGBackend::new(out, (900, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let panels = root.split_evenly((cols.len(), 1));
    let t_min = table.rows[0][0];
    let t_max = table.rows[table.rows.len() - 1][0].max(t_min + 1e-12);
    for (panel, (&c, name)) in panels.iter().zip(cols.iter().zip(vars)) {
        let ys = table.rows.iter().map(|r| r[c]).filter(|y| y.is_finite());
        let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        });
        let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
        let pad = ((hi - lo) * 0.05).max(1e-12 * hi.abs().max(1.0));
        let mut chart = ChartBuilder::on(panel)
            .caption(name, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(70)
            .build_cartesian_2d(t_min..t_max, (lo - pad)..(hi + pad))
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .draw()
            .map_err(|e| err(&e))?;
        chart
            .draw_series(LineSeries::new(
                table.rows.iter().map(|r| (r[0], r[c])),
                &BLUE,
            ))
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
