//! The four-FMU ascent of examples/master_ascent (with its component-level .ssv files) flown
//! by the master, in process, from the runway to the guidance defaults' 100 x 400 km orbit.

mod master_support;

use arcc::master::results::Table;
use arcc::master::{self, Options, Wiring};
use master_support::{product_fmus, root};

/// Runway to orbit through `arcc::master`: the run must end on `guidance.mission_complete`
/// (not on the stop time or the below-ground stop) in the target orbit, without exceeding the
/// guidance's dynamic-pressure limit on the way.
#[test]
fn regress_master_ascent_reaches_orbit() {
    let root = root();
    product_fmus();
    let w = Wiring::load(
        &root.join("examples/master_ascent/SystemStructure.ssd"),
        &[],
    )
    .unwrap();
    let opts = Options {
        stop_when: vec![
            "guidance.mission_complete".into(),
            "vehicle_dynamics.altitude_m < -1".into(),
        ],
        record: vec![
            "vehicle_dynamics.periapsis_altitude_m".into(),
            "vehicle_dynamics.apoapsis_altitude_m".into(),
            "vehicle_dynamics.dynamic_pressure_pa".into(),
        ],
        ..Options::default()
    };
    let mut t = Table::default();
    let s = master::run(&w, &opts, &mut t).unwrap();
    assert!(
        s.stop_reason.contains("guidance.mission_complete"),
        "stopped at t = {} s: {}",
        s.end_time_s,
        s.stop_reason
    );
    let last = t.rows.last().unwrap();
    let (periapsis_m, apoapsis_m) = (last[1], last[2]);
    // Tolerances of issue 6's guidance requirements (periapsis within 2 km, apoapsis within
    // 10 km of the target); the measured run (README.md) is within 20 m of both.
    assert!(
        (periapsis_m - 100e3).abs() <= 2e3,
        "periapsis {periapsis_m} m at t = {} s",
        s.end_time_s
    );
    assert!(
        (apoapsis_m - 400e3).abs() <= 10e3,
        "apoapsis {apoapsis_m} m at t = {} s",
        s.end_time_s
    );
    // The guidance's max_dynamic_pressure_pa default (60 kPa) holds over the whole ascent.
    let max_q_pa = t.rows.iter().map(|r| r[3]).fold(0.0, f64::max);
    assert!(max_q_pa <= 60e3, "max dynamic pressure {max_q_pa} Pa");
}
