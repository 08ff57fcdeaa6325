//! L/D max against Mach: for each Mach, the largest lift-to-drag ratio over α 0–30° (0.1°
//! steps), with its α and the zero-lift drag, written as `ld_max.csv` (docs/aero.md compares
//! it with published lifting bodies).

use arcc::aero::{Aerodynamics, FlightCondition};
use std::fmt::Write as _;

/// The Mach numbers of the table.
pub const MACHS: [f64; 14] = [
    0.3, 0.8, 1.5, 2.0, 3.0, 3.6, 4.0, 5.0, 6.0, 8.0, 10.0, 15.0, 20.0, 25.0,
];

/// (L/D max, α at it in degrees, CD at α = 0) at `mach`.
pub fn ld_max(
    aero: &Aerodynamics,
    mach: f64,
    temperature_k: f64,
    reynolds: f64,
) -> Result<(f64, f64, f64), arcc::aero::AeroError> {
    let at = |alpha_deg: f64| {
        let c =
            FlightCondition::unpowered(mach, alpha_deg.to_radians(), 0.0, temperature_k, reynolds);
        aero.evaluate(&c)
    };
    let mut best = (f64::MIN, 0.0);
    for i in 0..=300 {
        let alpha = 0.1 * f64::from(i);
        let ld = at(alpha)?.lift_to_drag();
        if ld > best.0 {
            best = (ld, alpha);
        }
    }
    Ok((best.0, best.1, at(0.0)?.cd))
}

/// The CSV text of the table.
pub fn table(
    aero: &Aerodynamics,
    temperature_k: f64,
    reynolds: f64,
) -> Result<String, Box<dyn std::error::Error>> {
    let mut csv = String::from("mach,ld_max,alpha_at_ld_max_deg,cd_alpha_0\n");
    for m in MACHS {
        let (ld, a, cd0) = ld_max(aero, m, temperature_k, reynolds)?;
        writeln!(csv, "{m},{ld:.3},{a:.1},{cd0:.5}")?;
    }
    Ok(csv)
}
