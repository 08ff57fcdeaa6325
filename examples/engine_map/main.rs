//! The ARCC engine's map with the default geometry: thrust, Isp, air flow, thrust augmentation
//! and phase against Mach along q = 25, 50 and 75 kPa from M 0 to 12, plus the vacuum point,
//! at full throttle, O/F 6, duct φ 1, α 0. Written as `engine_map.csv` and `engine_map.svg` in
//! the output directory (first argument, default `target/engine_map`).
//!
//! Each q line is flown in increasing Mach with one warm state, as an ascent would, so the
//! phase hysteresis acts as it does in flight. Where q cannot be reached even at sea level
//! (low Mach), the line runs along sea level and its q is lower.

use arcc::engine::arcc::{ArccInputs, Warm};
use arcc::engine::{ArccEngine, ArccParams};
use arcc::plot::{panels_svg, Panel};
use std::fmt::Write as _;
use std::path::PathBuf;

const Q_LINES_PA: [f64; 3] = [25_000.0, 50_000.0, 75_000.0];

fn main() -> anyhow::Result<()> {
    let out = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("target/engine_map"));
    std::fs::create_dir_all(&out)?;
    let engine = ArccEngine::new(ArccParams::DEFAULT)?;
    let mut csv = String::from(
        "q_pa,mach,altitude_m,operating_phase,constraint,thrust_n,specific_impulse_s,\
         air_flow_kg_s,propellant_flow_kg_s,thrust_augmentation,specific_thrust_air_n_s_kg\n",
    );
    let mut lines: Vec<[Vec<(f64, f64)>; 5]> = Vec::new();
    for &q in &Q_LINES_PA {
        let mut warm = Warm::default();
        let mut series: [Vec<(f64, f64)>; 5] = Default::default();
        for i in 0..=120 {
            let mach = 0.1 * f64::from(i);
            let h = arcc::atmosphere::altitude_for_dynamic_pressure(mach, q)
                .unwrap_or(0.0)
                .max(0.0);
            let x = ArccInputs::full_throttle_at(mach, h, 0.0)?;
            let o = match engine.evaluate(&x, &mut warm) {
                Ok(o) => o,
                Err(e) => {
                    eprintln!("q {q} Pa, M {mach:.1}: {e}");
                    continue;
                }
            };
            writeln!(
                csv,
                "{q},{mach:.1},{h:.1},{},{:?},{},{},{},{},{},{}",
                o.operating_phase as i32,
                o.constraint,
                o.thrust_axial_n,
                o.specific_impulse_s,
                o.air_flow_kg_s,
                o.propellant_flow_kg_s,
                o.thrust_augmentation,
                o.specific_thrust_air_n_s_kg
            )?;
            let values = [
                o.thrust_axial_n / 1e6,
                o.specific_impulse_s,
                o.air_flow_kg_s,
                o.thrust_augmentation,
                f64::from(o.operating_phase as i32),
            ];
            for (s, v) in series.iter_mut().zip(values) {
                s.push((mach, v));
            }
        }
        lines.push(series);
    }
    // The vacuum point: the rockets alone with the whole expansion.
    let vac = engine.evaluate(
        &ArccInputs {
            mach: 25.0,
            ambient_pressure_pa: 0.0,
            ambient_temperature_k: 200.0,
            alpha_rad: 0.0,
            throttle: 1.0,
            mixture_ratio: 6.0,
            duct_equivalence_ratio: 1.0,
        },
        &mut Warm::default(),
    )?;
    writeln!(
        csv,
        "0,vacuum,,{},{:?},{},{},0,{},{},0",
        vac.operating_phase as i32,
        vac.constraint,
        vac.thrust_axial_n,
        vac.specific_impulse_s,
        vac.propellant_flow_kg_s,
        vac.thrust_augmentation
    )?;
    arcc::outfile::write(&out.join("engine_map.csv"), csv.as_bytes())?;
    let titles = [
        ("thrust", "thrust (MN)"),
        ("specific impulse on all propellant", "Isp (s)"),
        ("air flow", "air flow (kg/s)"),
        ("thrust augmentation", "F / F rockets alone"),
        ("phase: 0 ejector, 1 ram, 2 scram, 3 rocket", "phase"),
    ];
    let panels: Vec<Panel> = titles
        .iter()
        .enumerate()
        .map(|(k, (title, y))| Panel {
            title: title.to_string(),
            x_label: "flight Mach number".into(),
            y_label: y.to_string(),
            lines: Q_LINES_PA
                .iter()
                .zip(&lines)
                .map(|(q, s)| (format!("q = {} kPa", q / 1000.0), s[k].clone()))
                .collect(),
        })
        .collect();
    panels_svg(
        &out.join("engine_map.svg"),
        &format!(
            "ARCC engine map, default geometry, full throttle, O/F 6 (vacuum Isp {:.1} s)",
            vac.specific_impulse_s
        ),
        &panels,
        2,
    )?;
    eprintln!("wrote {}/engine_map.csv and engine_map.svg", out.display());
    Ok(())
}
