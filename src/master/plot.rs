//! Plots chosen variables of a run against time to an SVG file, one panel each, through the
//! project's one plotting module ([`crate::plot`]).

use super::error::{MasterError, Result};
use super::results::Table;
use crate::plot::{panels_svg, Panel};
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
    let panels: Vec<Panel> = cols
        .iter()
        .zip(vars)
        .map(|(&c, name)| Panel {
            title: name.clone(),
            x_label: "time (s)".into(),
            y_label: name.rsplit('.').next().unwrap_or(name).to_string(),
            lines: vec![(
                name.clone(),
                table.rows.iter().map(|r| (r[0], r[c])).collect(),
            )],
        })
        .collect();
    let title = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let columns = if panels.len() > 3 { 2 } else { 1 };
    panels_svg(out, &title, &panels, columns)
        .map_err(|e| MasterError::Setting(format!("{}: plotting failed: {e:#}", out.display())))
}
