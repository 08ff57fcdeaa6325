//! Aerodynamic map of the default vehicle: CL, CD and L/D against Mach at several angles of
//! attack, written as `aero_map.csv` and `aero_map.svg` in the output directory (first argument,
//! default `target/aero_map`), and L/D max against Mach as `ld_max.csv` (printed too).
//!
//! The Reynolds number follows a representative ascent: `Re = 2e8` on the 65 m body at every
//! Mach (the constant-q climb keeps ρV roughly constant), at 220 K, engine off, elevon neutral.

mod ld_max;

use arcc::aero::{Aerodynamics, FlightCondition, Vehicle};
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::PathBuf;

const ALPHAS_DEG: [f64; 5] = [0.0, 5.0, 10.0, 15.0, 20.0];
const REYNOLDS: f64 = 2.0e8;

/// One point of a series: (CL, CD, L/D).
type Point = (f64, f64, f64);
/// A panel: its name, the quantity it plots, and its y range.
type Panel = (&'static str, fn(&Point) -> f64, f64, f64);
const TEMPERATURE_K: f64 = 220.0;

fn machs() -> Vec<f64> {
    (0..=250).map(|i| 0.1 * f64::from(i)).collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("target/aero_map"));
    std::fs::create_dir_all(&out)?;
    let aero = Aerodynamics::new(Vehicle::default())?;

    // rows[alpha][mach] = (cl, cd, l/d)
    let mut rows: Vec<Vec<Point>> = Vec::new();
    let mut csv = String::from("mach,alpha_deg,cl,cd,cm,lift_to_drag\n");
    for &alpha_deg in &ALPHAS_DEG {
        let mut series = Vec::new();
        for &m in &machs() {
            let c =
                FlightCondition::unpowered(m, alpha_deg.to_radians(), 0.0, TEMPERATURE_K, REYNOLDS);
            let k = aero.evaluate(&c)?;
            writeln!(
                csv,
                "{m:.2},{alpha_deg},{:.6},{:.6},{:.6},{:.4}",
                k.cl,
                k.cd,
                k.cm,
                k.lift_to_drag()
            )?;
            series.push((k.cl, k.cd, k.lift_to_drag()));
        }
        rows.push(series);
    }
    let csv_path = out.join("aero_map.csv");
    std::fs::write(&csv_path, csv)?;
    let ld_path = out.join("ld_max.csv");
    std::fs::write(&ld_path, ld_max::table(&aero, TEMPERATURE_K, REYNOLDS)?)?;
    print!("{}", std::fs::read_to_string(&ld_path)?);

    let svg_path = out.join("aero_map.svg");
    let root = SVGBackend::new(&svg_path, (900, 1100)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((3, 1));
    let ms = machs();
    let plots: [Panel; 3] = [
        ("CL", |r| r.0, -0.1, 1.1),
        ("CD", |r| r.1, 0.0, 0.5),
        ("L/D", |r| r.2, -1.0, 6.0),
    ];
    for (area, (name, pick, lo, hi)) in panels.iter().zip(plots) {
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{name} against Mach"), ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..25.0, lo..hi)?;
        chart.configure_mesh().x_desc("Mach").y_desc(name).draw()?;
        for (i, series) in rows.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    ms.iter().zip(series).map(|(&m, r)| (m, pick(r))),
                    color.stroke_width(2),
                ))?
                .label(format!("α = {}°", ALPHAS_DEG[i]))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], color));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
    }
    root.present()?;
    println!("wrote {} and {}", csv_path.display(), svg_path.display());
    Ok(())
}
