//! Faults during a run in the master: a Discard retried with smaller steps or ending the run
//! with the last common point kept, an fmi2Error that stops cleanly and keeps the CSV, and the
//! stop conditions of a flight (impact, burnout).

mod master_support;

use arcc::master::results::{Csv, NoRows};
use arcc::master::{self, Algorithm, Options, Wiring};
use master_support::*;

/// A system of one `mt_faulty` with one parameter set, 1 s in steps of 0.1 s, in its own
/// scratch directory.
fn faulty(dir: &str, param: &str, value: f64) -> (std::path::PathBuf, std::path::PathBuf) {
    let d = scratch(dir);
    let ssd = write_ssd(
        &d,
        &[Comp("f", fmu("mt_faulty"), &[(param, value)])],
        &[],
        1.0,
        0.1,
    );
    (d, ssd)
}

/// The faulty FMU discards steps above 0.03 s; the master halves 0.1 s steps twice (0.025 s),
/// restores and retries, and the integral of u = 1 is still exact at the end.
#[test]
fn prop_discard_is_retried_with_smaller_steps() {
    let (_, ssd) = faulty("discard", "max_step_s", 0.03);
    let (s, t) = run_table(&ssd, &Options::default());
    assert_eq!(s.stop_reason, "stop time reached");
    // Each 0.1 s grid step: two rejections (0.1, 0.05), then four 0.025 s sub-steps.
    assert_eq!(s.rejections, 20);
    assert_eq!(s.steps, 40);
    let last = t.rows.last().unwrap();
    assert!((last[0] - 1.0).abs() < 1e-12);
    assert!((last[col(&t, "f.x")] - 1.0).abs() < 1e-12);
    assert_eq!(last[col(&t, "f.steps")], 40.0);
}

/// A lone FMU that ends the simulation inside a step (fmi2Discard, then fmi2Terminated with
/// fmi2LastSuccessfulTime 0.35 s) stops the run there, with a reason that names the FMU and
/// the time it reached, no retry and no error; its last row is at 0.35 s, as fmpy writes it
/// (Reference FMU Stair: the results go to 9.0 s).
#[test]
fn prop_discard_with_terminated_keeps_a_lone_fmus_last_point() {
    let (_, ssd) = faulty("terminated", "terminate_time_s", 0.35);
    let (s, t) = run_table(&ssd, &Options::default());
    assert!(
        s.stop_reason
            .contains("f ended the simulation (fmi2Terminated)"),
        "{}",
        s.stop_reason
    );
    assert!(
        s.stop_reason.contains("it reached t = 0.35 s"),
        "{}",
        s.stop_reason
    );
    // The FMU reports its own stop time; 1e-12 covers the rounding of 0.3 + 0.05.
    assert!((s.end_time_s - 0.35).abs() < 1e-12, "{}", s.end_time_s);
    assert_eq!(
        s.rejections, 1,
        "no retry once the FMU says it has terminated"
    );
    let last = t.rows.last().unwrap();
    assert!((last[0] - 0.35).abs() < 1e-12);
    // x integrates u = 1 up to where the FMU stopped.
    assert!((last[col(&t, "f.x")] - 0.35).abs() < 1e-12, "{last:?}");
    assert!((t.rows[t.rows.len() - 2][0] - 0.3).abs() < 1e-12);
}

/// In a system, the terminating FMU's point is kept only when every FMU reached it: with
/// Jacobi (all step) and the FMU stopping at the step's end (0.4 s) the last row is 0.4 s;
/// when it stops inside the step (0.35 s) the results end at the step's start (0.3 s), the
/// last point where every FMU agrees.
#[test]
fn prop_discard_with_terminated_in_a_system_keeps_only_a_common_point() {
    for (stop_at, last_row) in [(0.4, 0.4), (0.35, 0.3)] {
        let d = scratch(&format!("terminated-system-{stop_at}"));
        let ssd = write_ssd(
            &d,
            &[
                Comp("f", fmu("mt_faulty"), &[("terminate_time_s", stop_at)]),
                Comp("i", fmu("mt_integrator"), &[]),
            ],
            &[("f.x", "i.u")],
            1.0,
            0.1,
        );
        let opts = Options {
            algorithm: Some(Algorithm::Jacobi),
            ..Options::default()
        };
        let (s, t) = run_table(&ssd, &opts);
        assert!(
            s.stop_reason.contains("fmi2Terminated"),
            "{}",
            s.stop_reason
        );
        // Grid times: 1e-12 covers n h rounding.
        assert!(
            (t.rows.last().unwrap()[0] - last_row).abs() < 1e-12,
            "terminate at {stop_at}: last row {:?}",
            t.rows.last()
        );
        assert!((s.end_time_s - last_row).abs() < 1e-12, "{}", s.end_time_s);
    }
}

/// A Discard that cannot be retried (rollback off) is an error that says how far the FMU got.
#[test]
fn prop_unretriable_discard_names_the_last_successful_time() {
    let (_, ssd) = faulty("discard-no-rollback", "max_step_s", 0.03);
    let w = Wiring::load(&ssd, &[]).unwrap();
    let opts = Options {
        rollback: false,
        ..Options::default()
    };
    let err = master::run(&w, &opts, &mut NoRows).unwrap_err().to_string();
    assert!(
        err.contains("f returned fmi2Discard (it reached t = 0 s"),
        "{err}"
    );
    assert!(err.contains("cannot be retried"), "{err}");
}

/// fmi2Error at t = 0.5 s stops the run with the FMU's message, and the CSV keeps every row
/// before it.
#[test]
fn prop_fmi2error_mid_run_stops_cleanly_and_keeps_csv() {
    let (d, ssd) = faulty("error", "error_time_s", 0.5);
    let w = Wiring::load(&ssd, &[]).unwrap();
    let out = d.join("out.csv");
    let mut csv = Csv::create(&out).unwrap();
    let err = master::run(&w, &Options::default(), &mut csv)
        .unwrap_err()
        .to_string();
    drop(csv);
    assert!(
        err.contains("f: fmi2DoStep returned fmi2Error at t = 0.4"),
        "{err}"
    );
    assert!(
        err.contains("planned failure at error_time_s = 0.5"),
        "{err}"
    );
    let (names, rows) = read_csv(&out);
    assert_eq!(names, ["time", "f.x", "f.steps"]);
    assert_eq!(rows.len(), 5, "rows at 0, 0.1, ..., 0.4");
    assert!((rows[4][1] - 0.4).abs() < 1e-12);
}

/// Stop conditions: a threshold on a variable and a Boolean output.
#[test]
fn prop_rocket_stops_on_impact_and_burnout() {
    let d = scratch("rocket");
    let ssd = write_ssd(
        &d,
        &[
            Comp("engine", fmu("mt_rocket"), &[]),
            Comp("body", fmu("mt_point_mass"), &[("mass0_kg", 1000.0)]),
        ],
        &[
            ("engine.thrust_n", "body.force_n"),
            ("engine.propellant_flow_kg_s", "body.propellant_flow_kg_s"),
        ],
        500.0,
        0.1,
    );
    let opts = Options {
        stop_when: vec!["body.altitude_m < 0".into()],
        ..Options::default()
    };
    let (s, t) = run_table(&ssd, &opts);
    assert!(
        s.stop_reason.contains("body.altitude_m < 0"),
        "{}",
        s.stop_reason
    );
    let last = t.rows.last().unwrap();
    assert!(last[col(&t, "body.altitude_m")] < 0.0);
    // Burn 50 s at 20 kN from 1000 kg losing 8 kg/s; the flight lasts well over 100 s.
    assert!(
        s.end_time_s > 100.0 && s.end_time_s < 500.0,
        "{}",
        s.end_time_s
    );
    let opts = Options {
        stop_when: vec!["engine.burnout".into()],
        ..Options::default()
    };
    let (s, _) = run_table(&ssd, &opts);
    // 400 kg at 8 kg/s lasts 50 s.
    assert!((s.end_time_s - 50.0).abs() < 1e-9, "{}", s.end_time_s);
}
