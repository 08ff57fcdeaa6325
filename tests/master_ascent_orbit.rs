//! The four-FMU ascents flown by the master, in process, from the runway to the guidance
//! defaults' 100 x 400 km orbit: examples/master_ascent (the ARCC engine) and
//! examples/rocket_ascent (the same airframe on the pure rocket), each with its
//! component-level .ssv files.

mod master_support;

use arcc::master::results::Table;
use arcc::master::{self, Options, Wiring};
use master_support::{product_fmus, root};

/// Runway to orbit through `arcc::master`: the run must end on `guidance.mission_complete`
/// (not on the stop time or the below-ground stop) in the target orbit, without exceeding the
/// guidance's dynamic-pressure limit on the way.
#[test]
fn regress_rocket_ascent_reaches_orbit() {
    reaches_orbit("examples/rocket_ascent/SystemStructure.ssd");
}

/// The same for the ARCC engine (examples/master_ascent), with the limits the guidance keeps.
#[test]
fn regress_arcc_ascent_reaches_orbit() {
    reaches_orbit("examples/master_ascent/SystemStructure.ssd");
}

fn reaches_orbit(system: &str) {
    let root = root();
    product_fmus();
    let w = Wiring::load(&root.join(system), &[]).unwrap();
    let opts = Options {
        stop_when: vec![
            "guidance.mission_complete".into(),
            "vehicle_dynamics.altitude_m < -1".into(),
        ],
        record: vec![
            "vehicle_dynamics.periapsis_altitude_m".into(),
            "vehicle_dynamics.apoapsis_altitude_m".into(),
            "vehicle_dynamics.dynamic_pressure_pa".into(),
            "guidance.throttle".into(),
            "engine.min_throttle".into(),
            "vehicle_dynamics.j2_periapsis_altitude_m".into(),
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
    let (apoapsis_m, j2_periapsis_m) = (last[2], last[6]);
    // Issue 11: the target periapsis is the lowest altitude under J2 (the osculating one at
    // insertion is about 7.7 km higher). Within 1 km of the target (the bound on
    // the lowest altitude over 10 orbits, tests/python/test_vehicle_dynamics_fmu.py); the
    // apoapsis within issue 6's 10 km. The measured run (README.md) is within 0.1 km of both.
    assert!(
        (j2_periapsis_m - 100e3).abs() <= 1e3,
        "J2 periapsis {j2_periapsis_m} m (osculating {}) at t = {} s",
        last[1],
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
    // The throttle floor (issue 11): at no step of the flight, cutoffs included, does the
    // guidance ask for a throttle the engine cannot run (inside (0, min_throttle)).
    let inside = t
        .rows
        .iter()
        .filter(|r| r[4] > 0.0 && r[4] < r[5])
        .map(|r| (r[0], r[4]))
        .collect::<Vec<_>>();
    assert!(
        inside.is_empty(),
        "commands inside the floor (t, throttle): {inside:?}"
    );
}
