//! Guidance flies the vehicle_dynamics core to orbit (the harness in guidance_harness/).

mod guidance_harness;
use guidance_harness::*;

#[test]
fn ascent_from_runway_reaches_100_by_400_km() {
    let tv = TestVehicle::default();
    let f = fly(&tv, tv.vehicle_params(), tv.guidance_params(), 0.1, 4000.0);
    println!("{}", f.summary());
    let nav = f.final_nav.expect("mission complete");
    assert!(
        (nav.periapsis_altitude_m - 100e3).abs() < 2e3,
        "{}",
        f.summary()
    );
    assert!(
        (nav.apoapsis_altitude_m - 400e3).abs() < 10e3,
        "{}",
        f.summary()
    );
}

#[test]
#[ignore]
fn trace() {
    let tv = TestVehicle::default();
    let f = fly(&tv, tv.vehicle_params(), tv.guidance_params(), 0.1, 4000.0);
    for s in f
        .samples
        .iter()
        .filter(|s| s.held.phase.number() >= 7)
        .step_by(20)
    {
        let n = &s.nav;
        println!("{:7.1} ph {} h {:8.0} V {:7.1} g {:6.2} th {:6.2} cmd {:6.2} a {:5.2} q {:7.0} thr {:5.3} el {:6.3} mc {:9.0} apo {:9.0} m {:7.0}",
            s.t_s, s.held.phase.number(), n.altitude_m, n.speed_m_s, n.flight_path_angle_rad.to_degrees(), n.pitch_rad.to_degrees(),
            s.held.pitch_command_rad.to_degrees(), n.alpha_rad.to_degrees(), n.dynamic_pressure_pa, s.held.throttle, s.held.elevon_rad.to_degrees(), s.held.control_moment_nm, n.apoapsis_altitude_m.min(1e9), n.mass_kg);
        if s.t_s > 4000.0 {
            break;
        }
    }
}
