//! The vehicle_dynamics FMU through its exported C functions, in-process.

#[path = "../../../tests/common/host.rs"]
mod host;

use arcc::fmi2::ffi::*;
use arcc::fmi2::Model;
use host::{callbacks, cstr, logged, Log};
use std::ptr::null_mut;
use vehicle_dynamics::{VehicleDynamics, Vr};

fn instance(log: &Log, name: &str) -> fmi2Component {
    let cb = callbacks(log);
    let name = cstr(name);
    let guid = cstr(VehicleDynamics::GUID);
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    c
}

use vehicle_dynamics::fmi2_exports::*;

unsafe fn setup(c: fmi2Component, in_flight: bool) {
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    if in_flight {
        let vr = [
            Vr::initial_altitude_m as u32,
            Vr::initial_speed_m_s as u32,
            Vr::initial_flight_path_angle_rad as u32,
        ];
        let val = [30e3, 1200.0, 0.1];
        assert_eq!(fmi2SetReal(c, vr.as_ptr(), 3, val.as_ptr()), fmi2OK);
        assert_eq!(
            fmi2SetBoolean(c, &(Vr::start_in_flight as u32), 1, &fmi2True),
            fmi2OK
        );
    }
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
}

const OUT: [Vr; 4] = [Vr::altitude_m, Vr::speed_m_s, Vr::pitch_rad, Vr::mass_kg];

unsafe fn outputs(c: fmi2Component) -> [f64; 4] {
    let vr = OUT.map(|v| v as u32);
    let mut x = [0.0; 4];
    assert_eq!(fmi2GetReal(c, vr.as_ptr(), 4, x.as_mut_ptr()), fmi2OK);
    x
}

unsafe fn drive(c: fmi2Component, t: f64, h: f64) {
    let vr = [
        Vr::thrust_axial_n as u32,
        Vr::lift_n as u32,
        Vr::aero_moment_nm as u32,
        Vr::propellant_flow_kg_s as u32,
    ];
    let val = [2.0e6 + 1e4 * t, 3.0e6, 1.0e5 * (t * 0.3).sin(), 300.0];
    assert_eq!(fmi2SetReal(c, vr.as_ptr(), 4, val.as_ptr()), fmi2OK);
    assert_eq!(fmi2DoStep(c, t, h, 0), fmi2OK);
}

/// Saving the state at t = 5 s and restoring it reproduces the rest of the trajectory bit
/// for bit, both from the in-memory state and from its serialized bytes.
#[test]
fn fmu_state_round_trip_is_bit_exact() {
    let log = Log::default();
    let c = instance(&log, "a");
    unsafe {
        setup(c, true);
        let h = 0.05;
        for k in 0..100 {
            drive(c, k as f64 * h, h);
        }
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), fmi2OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        let mut first = Vec::new();
        for k in 100..200 {
            drive(c, k as f64 * h, h);
            first.push(outputs(c));
        }
        for restore_from_bytes in [false, true] {
            if restore_from_bytes {
                let mut s2: fmi2FMUstate = null_mut();
                assert_eq!(
                    fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut s2),
                    fmi2OK
                );
                assert_eq!(fmi2SetFMUstate(c, s2), fmi2OK);
                fmi2FreeFMUstate(c, &mut s2);
            } else {
                assert_eq!(fmi2SetFMUstate(c, s), fmi2OK);
            }
            for (i, k) in (100..200).enumerate() {
                drive(c, k as f64 * h, h);
                let again = outputs(c);
                for j in 0..4 {
                    assert_eq!(
                        again[j].to_bits(),
                        first[i][j].to_bits(),
                        "step {k}, {:?}",
                        OUT[j]
                    );
                }
            }
        }
        fmi2FreeFMUstate(c, &mut s);
        fmi2FreeInstance(c);
    }
}

/// Two instances side by side do not see each other's state.
#[test]
fn two_instances_are_independent() {
    let log = Log::default();
    let a = instance(&log, "a");
    let b = instance(&log, "b");
    unsafe {
        setup(a, true);
        setup(b, false);
        let solo = {
            let log2 = Log::default();
            let c = instance(&log2, "solo");
            setup(c, true);
            for k in 0..50 {
                drive(c, k as f64 * 0.1, 0.1);
            }
            let x = outputs(c);
            fmi2FreeInstance(c);
            x
        };
        for k in 0..50 {
            drive(a, k as f64 * 0.1, 0.1);
            assert_eq!(fmi2DoStep(b, k as f64 * 0.1, 0.1, 0), fmi2OK);
        }
        assert_eq!(outputs(a), solo);
        let on_ground = {
            let mut x = 0;
            assert_eq!(
                fmi2GetBoolean(b, &(Vr::on_ground as u32), 1, &mut x),
                fmi2OK
            );
            x
        };
        assert_eq!(on_ground, fmi2True);
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

#[test]
fn nan_force_input_names_the_variable() {
    let log = Log::default();
    let c = instance(&log, "nan");
    unsafe {
        setup(c, false);
        let x = f64::NAN;
        assert_eq!(fmi2SetReal(c, &(Vr::drag_n as u32), 1, &x), fmi2Error);
        assert!(logged(&log, fmi2Error, &["`drag_n`"]));
        fmi2FreeInstance(c);
    }
}

#[test]
fn bad_parameter_fails_initialization_with_its_name() {
    let log = Log::default();
    let c = instance(&log, "bad");
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        let vr = [Vr::start_in_flight as u32];
        assert_eq!(fmi2SetBoolean(c, vr.as_ptr(), 1, &fmi2True), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Error);
        assert!(logged(&log, fmi2Error, &["initial_speed_m_s"]));
        fmi2FreeInstance(c);
    }
}
