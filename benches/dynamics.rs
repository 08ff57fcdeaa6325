//! One vehicle_dynamics macro step (h = 0.01 s): the RK4 integration alone, and with the
//! navigation outputs the FMU publishes after every step.

use arcc::dynamics::{Vehicle, VehicleInputs, VehicleParams};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn climbing() -> (Vehicle, VehicleInputs) {
    let p = VehicleParams {
        start_in_flight: true,
        initial_altitude_m: 25e3,
        initial_speed_m_s: 1500.0,
        initial_flight_path_angle_rad: 0.1,
        initial_pitch_rad: 0.15,
        ..Default::default()
    };
    let u = VehicleInputs {
        thrust_axial_n: 3.0e6,
        lift_n: 2.5e6,
        drag_n: 3.0e5,
        aero_moment_nm: 1.0e4,
        propellant_flow_kg_s: 700.0,
        ..Default::default()
    };
    (Vehicle::new(p, 0.0).unwrap(), u)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("vehicle_dynamics");
    let (mut v, u) = climbing();
    let mut t = 0.0;
    g.bench_function("macro_step_h0.01", |b| {
        b.iter(|| {
            v.step(black_box(&u), t, 0.01).unwrap();
            t += 0.01;
        })
    });
    let (mut v, u) = climbing();
    let mut t = 0.0;
    g.bench_function("macro_step_h0.01_with_outputs", |b| {
        b.iter(|| {
            v.step(black_box(&u), t, 0.01).unwrap();
            t += 0.01;
            black_box(v.navigation().unwrap())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
