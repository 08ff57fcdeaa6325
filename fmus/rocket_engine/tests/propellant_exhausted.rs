//! The `propellant_exhausted` input from vehicle_dynamics switches the engine off.

use arcc::fmi2::{Model, Values};
use rocket_engine::{RocketEngineFmu as M, Vr};

/// At full throttle the engine thrusts and flows; once the tanks are reported empty, thrust,
/// flow and specific impulse are zero whatever the throttle (no mass can leave empty tanks).
#[test]
fn regress_empty_tanks_give_no_thrust() {
    let mut values = Values::from_table(M::variables());
    let mut m = M::new();
    m.initialize(&values, 0.0).unwrap();
    values.set_real(Vr::throttle, 1.0);
    values.set_real(Vr::ambient_pressure_pa, 101_325.0);
    m.update_outputs(&mut values).unwrap();
    assert!(values.real(Vr::thrust_axial_n) > 1e6);
    assert!(values.real(Vr::propellant_flow_kg_s) > 100.0);
    values.set_boolean(Vr::propellant_exhausted, true);
    m.update_outputs(&mut values).unwrap();
    for vr in [
        Vr::thrust_axial_n,
        Vr::propellant_flow_kg_s,
        Vr::specific_impulse_s,
    ] {
        assert_eq!(values.real(vr), 0.0);
    }
}
