//! Drives the vehicle_dynamics core from the runway: a takeoff roll at constant thrust with
//! a simple lift model, rotation, liftoff and a powered climb, then engine cutoff and a
//! ballistic arc back to the ground. Writes `<out>/takeoff_and_coast.csv` and an SVG plot.
//!
//! `--scenario coast` and `--scenario roll` write the two reference runs that the Python
//! suite compares with fmpy driving the packaged FMU (same inputs, same steps).
//!
//! Run: `cargo run --release --example takeoff_and_coast -- --out out`

use arcc::constants::G0_M_S2;
use arcc::dynamics::{Navigation, Vehicle, VehicleInputs, VehicleParams};
use arcc::plot::{panels_svg, Panel};
use std::io::Write;
use std::path::PathBuf;

/// Simple aerodynamics for the demo only: CL = CLα α with CLα = 2.5 /rad, CD = 0.02 + 0.4 CL²,
/// S = 700 m². A PD pitch law rotates to 30° at 110 m/s and holds it during the 120 s burn,
/// then holds α = 0 (no lift): a ballistic arc with drag.
fn demo_inputs(nav: &Navigation, t: f64) -> VehicleInputs {
    let s_ref = 700.0;
    let cl = 2.5 * nav.alpha_rad;
    let cd = 0.02 + 0.4 * cl * cl;
    let q = nav.dynamic_pressure_pa;
    let burning = t < 120.0;
    let rotate = nav.speed_m_s > 110.0 || !nav.on_ground;
    let pitch_target = if burning && rotate {
        30f64.to_radians()
    } else {
        nav.flight_path_angle_rad
    };
    let moment = if rotate {
        // A PD pitch law standing in for guidance and elevons (the guidance FMU does this).
        8.0e7 * (2.0 * (pitch_target - nav.pitch_rad) - 2.5 * nav.pitch_rate_rad_s)
    } else {
        0.0
    };
    VehicleInputs {
        thrust_axial_n: if burning { 5.0e6 } else { 0.0 },
        propellant_flow_kg_s: if burning {
            5.0e6 / (G0_M_S2 * 430.0)
        } else {
            0.0
        },
        lift_n: q * s_ref * cl,
        drag_n: q * s_ref * cd,
        aero_moment_nm: 0.0,
        control_moment_nm: moment,
        ..Default::default()
    }
}

/// The inputs as a function of the navigation state and time.
type InputLaw = Box<dyn Fn(&Navigation, f64) -> VehicleInputs>;

struct Args {
    scenario: String,
    out: PathBuf,
    step_s: f64,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        scenario: "demo".into(),
        out: PathBuf::from("out"),
        step_s: 0.05,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut val = || it.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--scenario" => a.scenario = val()?,
            "--out" => a.out = PathBuf::from(val()?),
            "--step" => a.step_s = val()?.parse().map_err(|e| format!("--step: {e}"))?,
            "-h" | "--help" => {
                return Err(
                    "usage: takeoff_and_coast [--scenario demo|coast|roll] [--out DIR] [--step S]"
                        .into(),
                )
            }
            _ => return Err(format!("unknown argument {flag}")),
        }
    }
    Ok(a)
}

const COLUMNS: [&str; 12] = [
    "altitude_m",
    "speed_m_s",
    "downrange_m",
    "flight_path_angle_rad",
    "pitch_rad",
    "alpha_rad",
    "mach",
    "dynamic_pressure_pa",
    "mass_kg",
    "apoapsis_altitude_m",
    "load_factor",
    "on_ground",
];

fn row(n: &Navigation) -> [f64; 12] {
    [
        n.altitude_m,
        n.speed_m_s,
        n.downrange_m,
        n.flight_path_angle_rad,
        n.pitch_rad,
        n.alpha_rad,
        n.mach,
        n.dynamic_pressure_pa,
        n.mass_kg,
        n.apoapsis_altitude_m,
        n.load_factor,
        f64::from(u8::from(n.on_ground)),
    ]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = parse()?;
    let (params, stop_s, inputs): (VehicleParams, f64, InputLaw) = match args.scenario.as_str() {
        "demo" => (VehicleParams::default(), 600.0, Box::new(demo_inputs)),
        // Ballistic coast from 80 km at 2.5 km/s climbing at 20°, no forces (fmpy comparison).
        "coast" => (
            VehicleParams {
                start_in_flight: true,
                initial_altitude_m: 80e3,
                initial_speed_m_s: 2500.0,
                initial_flight_path_angle_rad: 20f64.to_radians(),
                ..Default::default()
            },
            200.0,
            Box::new(|_: &Navigation, _| VehicleInputs::default()),
        ),
        // Takeoff roll at constant inputs (fmpy comparison).
        "roll" => (
            VehicleParams::default(),
            40.0,
            Box::new(|_: &Navigation, _| VehicleInputs {
                thrust_axial_n: 1.5e6,
                drag_n: 2.0e4,
                lift_n: 1.0e6,
                propellant_flow_kg_s: 350.0,
                ..Default::default()
            }),
        ),
        s => return Err(format!("unknown scenario {s}").into()),
    };
    std::fs::create_dir_all(&args.out)?;
    let csv_path = args.out.join(format!(
        "{}.csv",
        if args.scenario == "demo" {
            "takeoff_and_coast"
        } else {
            &args.scenario
        }
    ));
    let mut csv = std::io::BufWriter::new(std::fs::File::create(&csv_path)?);
    writeln!(csv, "time,{}", COLUMNS.join(","))?;
    let mut v = Vehicle::new(params, 0.0)?;
    let n_steps = (stop_s / args.step_s).round() as usize;
    let mut rows = Vec::with_capacity(n_steps + 1);
    let mut liftoff = None;
    for k in 0..=n_steps {
        let t = k as f64 * args.step_s;
        let nav = v.navigation()?;
        let r = row(&nav);
        writeln!(csv, "{t},{}", r.map(|x| format!("{x:.17e}")).join(","))?;
        rows.push((t, r));
        if liftoff.is_none() && !nav.on_ground {
            liftoff = Some((t, nav.downrange_m));
        }
        if k == n_steps || (args.scenario == "demo" && k > 0 && nav.on_ground && liftoff.is_some())
        {
            break;
        }
        v.step(&inputs(&nav, t), t, args.step_s)?;
    }
    csv.flush()?;
    println!("wrote {} ({} rows)", csv_path.display(), rows.len());
    if args.scenario == "demo" {
        let (t_end, last) = rows.last().copied().unwrap_or_default();
        let top = rows.iter().map(|(_, r)| r[0]).fold(f64::MIN, f64::max);
        if let Some((t, s)) = liftoff {
            println!("liftoff at t = {t:.2} s after {s:.0} m; apex {:.1} km; end t = {t_end:.1} s, {:.1} km downrange", top / 1e3, last[2] / 1e3);
        }
        let series = |i: usize, scale: f64| {
            rows.iter()
                .map(|(t, r)| (*t, r[i] * scale))
                .collect::<Vec<_>>()
        };
        let panel = |title: &str, y: &str, lines: Vec<(String, Vec<(f64, f64)>)>| Panel {
            title: title.into(),
            x_label: "time (s)".into(),
            y_label: y.into(),
            lines,
        };
        let deg = 180.0 / std::f64::consts::PI;
        let panels = [
            panel(
                "Altitude",
                "altitude (km)",
                vec![("altitude".into(), series(0, 1e-3))],
            ),
            panel(
                "Speed and Mach",
                "speed (m/s), Mach x 100",
                vec![
                    ("speed".into(), series(1, 1.0)),
                    ("Mach x 100".into(), series(6, 100.0)),
                ],
            ),
            panel(
                "Attitude",
                "angle (deg)",
                vec![
                    ("pitch".into(), series(4, deg)),
                    ("flight path".into(), series(3, deg)),
                    ("alpha".into(), series(5, deg)),
                ],
            ),
            Panel {
                title: "Trajectory".into(),
                x_label: "downrange (km)".into(),
                y_label: "altitude (km)".into(),
                lines: vec![(
                    "path".into(),
                    rows.iter()
                        .map(|(_, r)| (r[2] * 1e-3, r[0] * 1e-3))
                        .collect(),
                )],
            },
        ];
        let svg = args.out.join("takeoff_and_coast.svg");
        panels_svg(
            &svg,
            "vehicle_dynamics: takeoff roll, powered climb, ballistic arc",
            &panels,
            2,
        )?;
        println!("wrote {}", svg.display());
    }
    Ok(())
}
