//! SVG plots of time series: a grid of panels, each with one or more named lines. Used by the
//! examples and the master's `--plot` option.

use anyhow::Context;
use plotters::prelude::*;
use std::path::Path;

/// One panel: a title, axis labels and its lines as (name, points).
pub struct Panel {
    /// Panel title.
    pub title: String,
    /// X-axis label (with unit).
    pub x_label: String,
    /// Y-axis label (with unit).
    pub y_label: String,
    /// The lines: name and (x, y) points.
    pub lines: Vec<(String, Vec<(f64, f64)>)>,
}

/// The most points drawn per line; longer series are thinned evenly (the last point kept).
const MAX_POINTS: usize = 2000;

const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

/// Tick labels with as many decimals as the axis span needs (about ten ticks, one decimal to
/// spare), trailing zeros trimmed: `400000`, `0.25`, `1.4`, not `400000.0`.
fn tick_label(span: f64) -> impl Fn(&f64) -> String {
    let step = (span / 10.0).abs();
    let decimals = if step > 0.0 && step.is_finite() {
        // One decimal more than the step's leading digit, so a tick at 0.25 on a 0.2-ish
        // grid is not rounded; the trimming below removes what is not needed.
        (1.0 - step.log10().floor()).clamp(0.0, 12.0) as usize
    } else {
        0
    };
    move |v: &f64| {
        let t = format!("{:.*}", decimals, v);
        let t = if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        };
        if t == "-0" {
            "0".to_string()
        } else {
            t
        }
    }
}

/// A corner of a panel's plotting area, where its legend goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Corner {
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
}

/// Share of each axis that a corner's legend box is taken to cover (a box of three lines of
/// names is about a third of a 520 × 360 panel's width and a quarter of its height).
const LEGEND_SHARE: (f64, f64) = (0.4, 0.35);

/// The corner of `x0..x1` × `y0..y1` that the fewest drawn points fall in, so that the legend
/// hides the least of the lines; ties in the order upper right, upper left, lower right,
/// lower left.
fn emptiest_corner(lines: &[(String, Vec<(f64, f64)>)], x: (f64, f64), y: (f64, f64)) -> Corner {
    let (sx, sy) = LEGEND_SHARE;
    let (wx, wy) = ((x.1 - x.0) * sx, (y.1 - y.0) * sy);
    let corners = [
        (Corner::UpperRight, x.1 - wx, x.1, y.1 - wy, y.1),
        (Corner::UpperLeft, x.0, x.0 + wx, y.1 - wy, y.1),
        (Corner::LowerRight, x.1 - wx, x.1, y.0, y.0 + wy),
        (Corner::LowerLeft, x.0, x.0 + wx, y.0, y.0 + wy),
    ];
    let count = |&(_, xa, xb, ya, yb): &(Corner, f64, f64, f64, f64)| {
        lines
            .iter()
            .flat_map(|(_, p)| thinned(p))
            .filter(|&(px, py)| px >= xa && px <= xb && py >= ya && py <= yb)
            .count()
    };
    // min_by_key keeps the first of equal counts.
    corners
        .iter()
        .min_by_key(|c| count(c))
        .map_or(Corner::UpperRight, |c| c.0)
}

/// The points of a line that are drawn: at most about [`MAX_POINTS`], evenly thinned, the
/// last one kept.
fn thinned(points: &[(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + '_ {
    let every = points.len().div_ceil(MAX_POINTS).max(1);
    points.iter().step_by(every).chain(points.last()).copied()
}

/// For a panel whose values are all whole numbers over a span of at most 12 (a phase, a
/// count), the number of y labels that puts one on each of them; `None` otherwise.
fn whole_number_labels(lines: &[(String, Vec<(f64, f64)>)]) -> Option<usize> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in lines.iter().flat_map(|(_, p)| p.iter().map(|q| q.1)) {
        if !v.is_finite() || v.fract() != 0.0 {
            return None;
        }
        (lo, hi) = (lo.min(v), hi.max(v));
    }
    (lo.is_finite() && hi - lo <= 12.0).then(|| (hi - lo) as usize + 1)
}

/// Draws `panels` in a grid of `columns` columns into an SVG file at `path`.
pub fn panels_svg(
    path: &Path,
    title: &str,
    panels: &[Panel],
    columns: usize,
) -> anyhow::Result<()> {
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns).max(1);
    let size = (520 * columns as u32, 360 * rows as u32 + 40);
    let mut svg = String::new();
    draw(&mut svg, size, title, panels, rows, columns)
        .with_context(|| format!("drawing {}", path.display()))?;
    crate::outfile::write(path, svg.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

/// Draws the panels into `svg`.
fn draw(
    svg: &mut String,
    size: (u32, u32),
    title: &str,
    panels: &[Panel],
    rows: usize,
    columns: usize,
) -> anyhow::Result<()> {
    let root = SVGBackend::with_string(svg, size).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 22))?;
    let areas = root.split_evenly((rows, columns));
    for (panel, area) in panels.iter().zip(areas) {
        let (x0, x1) = range(panel.lines.iter().flat_map(|(_, p)| p.iter().map(|q| q.0)));
        let (y0, y1) = range(panel.lines.iter().flat_map(|(_, p)| p.iter().map(|q| q.1)));
        let mut chart = ChartBuilder::on(&area)
            .caption(&panel.title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let (x_tick, y_tick) = (tick_label(x1 - x0), tick_label(y1 - y0));
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(panel.x_label.as_str())
            .y_desc(panel.y_label.as_str())
            .x_label_formatter(&x_tick)
            .y_label_formatter(&y_tick);
        if let Some(n) = whole_number_labels(&panel.lines) {
            mesh.y_labels(n);
        }
        mesh.draw()?;
        for (i, (name, points)) in panel.lines.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            // At most about MAX_POINTS points per line: plenty for the eye, small files.
            chart
                .draw_series(LineSeries::new(thinned(points), colour.stroke_width(2)))?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2))
                });
        }
        if panel.lines.len() > 1 {
            let position = match emptiest_corner(&panel.lines, (x0, x1), (y0, y1)) {
                Corner::UpperRight => SeriesLabelPosition::UpperRight,
                Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
                Corner::LowerRight => SeriesLabelPosition::LowerRight,
                Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
            };
            chart
                .configure_series_labels()
                .position(position)
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()?;
        }
    }
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{emptiest_corner, tick_label, whole_number_labels, Corner};

    fn line(points: Vec<(f64, f64)>) -> Vec<(String, Vec<(f64, f64)>)> {
        vec![("a".to_string(), points)]
    }

    #[test]
    fn the_legend_goes_to_the_corner_the_lines_leave_empty() {
        let x = |k: usize| k as f64 / 100.0;
        // Rising from lower left to upper right: both other corners are empty, upper left first.
        let rising = line((0..=100).map(|k| (x(k), x(k))).collect());
        assert_eq!(
            emptiest_corner(&rising, (0.0, 1.0), (0.0, 1.0)),
            Corner::UpperLeft
        );
        // Along the top: a lower corner, the right one first.
        let top = line((0..=100).map(|k| (x(k), 0.95)).collect());
        assert_eq!(
            emptiest_corner(&top, (0.0, 1.0), (0.0, 1.0)),
            Corner::LowerRight
        );
        // A peak in the middle and low at both ends (the engine map's thrust): an upper one.
        let peak = line(
            (0..=100)
                .map(|k| (x(k), 0.1 + 0.8 * (1.0 - (2.0 * x(k) - 1.0).abs())))
                .collect(),
        );
        assert_eq!(
            emptiest_corner(&peak, (0.0, 1.0), (0.0, 1.0)),
            Corner::UpperRight
        );
        // Everywhere low, then high at the right only: upper left.
        let late = line(
            (0..=100)
                .map(|k| (x(k), if k > 80 { 0.9 } else { 0.1 }))
                .collect(),
        );
        assert_eq!(
            emptiest_corner(&late, (0.0, 1.0), (0.0, 1.0)),
            Corner::UpperLeft
        );
    }

    #[test]
    fn whole_numbers_get_a_label_each_and_others_the_default() {
        let phases = line(vec![(0.0, 0.0), (1.0, 1.0), (2.0, 3.0)]);
        assert_eq!(whole_number_labels(&phases), Some(4));
        assert_eq!(
            whole_number_labels(&line(vec![(0.0, 0.5), (1.0, 2.0)])),
            None
        );
        assert_eq!(
            whole_number_labels(&line(vec![(0.0, 0.0), (1.0, 40.0)])),
            None
        );
        assert_eq!(whole_number_labels(&line(vec![(0.0, f64::NAN)])), None);
        assert_eq!(whole_number_labels(&line(vec![])), None);
    }

    #[test]
    fn tick_labels_carry_only_the_decimals_the_span_needs() {
        let big = tick_label(420_000.0);
        assert_eq!(big(&400_000.0), "400000");
        assert_eq!(big(&0.0), "0");
        let small = tick_label(1.6);
        assert_eq!(small(&1.4), "1.4");
        assert_eq!(small(&-0.2), "-0.2");
        assert_eq!(small(&0.25), "0.25");
        assert_eq!(small(&0.0), "0");
        assert_eq!(tick_label(0.02)(&0.015), "0.015");
        assert_eq!(tick_label(0.0)(&3.0), "3");
    }
}
