//! The FMU's outputs are the physics core's, and bad input becomes a model error naming it.

use aerodynamics::{AeroModel, Vr, VARIABLES};
use arcc::aero::{friction, Aerodynamics, FlightCondition, Vehicle};
use arcc::fmi2::{Model, ModelError, Values};

fn values() -> Values {
    let mut v = Values::from_table(VARIABLES);
    v.set_real(Vr::mach, 3.0);
    v.set_real(Vr::dynamic_pressure_pa, 40_000.0);
    v.set_real(Vr::ambient_density_kg_m3, 0.03);
    v.set_real(Vr::ambient_temperature_k, 220.0);
    v.set_real(Vr::speed_m_s, 890.0);
    v.set_real(Vr::alpha_rad, 0.1);
    v.set_real(Vr::elevon_rad, -0.05);
    v.set_real(Vr::nozzle_exit_pressure_ratio, 2.0);
    v.set_real(Vr::nozzle_exit_mach, 3.0);
    v
}

#[test]
fn regress_outputs_are_the_core_values() {
    let mut v = values();
    let mut m = AeroModel::new();
    m.initialize(&v, 0.0).unwrap();
    m.update_outputs(&mut v).unwrap();
    let aero = Aerodynamics::new(Vehicle::default()).unwrap();
    let re = friction::reynolds_number(0.03, 890.0, 65.0, 220.0);
    let k = aero
        .evaluate(&FlightCondition {
            mach: 3.0,
            alpha_rad: 0.1,
            elevon_rad: -0.05,
            ambient_temperature_k: 220.0,
            reynolds_number: re,
            nozzle_exit_pressure_ratio: 2.0,
            nozzle_exit_mach: 3.0,
        })
        .unwrap();
    // Same code path, same inputs: equal to the last bit.
    assert_eq!(v.real(Vr::lift_coefficient), k.cl);
    assert_eq!(v.real(Vr::drag_coefficient), k.cd);
    assert_eq!(v.real(Vr::moment_coefficient), k.cm);
    assert_eq!(v.real(Vr::lift_n), 40_000.0 * 780.0 * k.cl);
    assert_eq!(v.real(Vr::aero_moment_nm), 40_000.0 * 780.0 * 65.0 * k.cm);
}

#[test]
fn bad_parameter_fails_initialization_by_name() {
    let mut v = values();
    v.set_real(Vr::cg_m, 80.0);
    let e = AeroModel::new().initialize(&v, 0.0).unwrap_err();
    assert!(
        matches!(&e, ModelError::Error(m) if m.contains("cg_m")),
        "{e:?}"
    );
}
