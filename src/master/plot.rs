//! Plots chosen variables of a run against time to an SVG file, one panel each, through the
//! project's one plotting module ([`crate::plot`]).

use super::error::{MasterError, Result};
use super::results::Table;
use crate::plot::{panels_svg, Panel};
use std::path::Path;

/// Draws `vars` (column names of `table`) against time into `out` (SVG), one panel each;
/// `unit_of` gives a variable's unit for its axis label (`None` or empty: no unit).
pub fn plot_svg(
    table: &Table,
    vars: &[String],
    out: &Path,
    unit_of: &dyn Fn(&str) -> Option<String>,
) -> Result<()> {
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
            y_label: axis_label(name, unit_of(name).as_deref()),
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

/// `vehicle_dynamics.speed_m_s` with unit `m/s` -> `speed (m/s)`: the variable's own name, its
/// unit suffix (the unit spelled with underscores, any case) moved into the brackets.
fn axis_label(name: &str, unit: Option<&str>) -> String {
    let short = name.rsplit('.').next().unwrap_or(name);
    let Some(unit) = unit.filter(|u| !u.is_empty()) else {
        return short.replace('_', " ");
    };
    let suffix = format!("_{}", unit.replace(['/', '.'], "_")).to_lowercase();
    let stem = if short.to_lowercase().ends_with(&suffix) && short.len() > suffix.len() {
        &short[..short.len() - suffix.len()]
    } else {
        short
    };
    format!("{} ({unit})", stem.replace('_', " "))
}

#[cfg(test)]
mod tests {
    use super::axis_label;

    #[test]
    fn axis_labels_move_the_unit_suffix_into_brackets() {
        assert_eq!(
            axis_label("vehicle_dynamics.speed_m_s", Some("m/s")),
            "speed (m/s)"
        );
        assert_eq!(
            axis_label("vehicle_dynamics.dynamic_pressure_pa", Some("Pa")),
            "dynamic pressure (Pa)"
        );
        assert_eq!(axis_label("g.pitch_rad", Some("rad")), "pitch (rad)");
        assert_eq!(axis_label("guidance.throttle", None), "throttle");
        assert_eq!(axis_label("e.thrust", Some("N")), "thrust (N)");
        assert_eq!(axis_label("sub.g1.y", Some("")), "y");
    }
}
