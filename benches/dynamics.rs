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

/// The J2 apsides vehicle_dynamics publishes in orbit (issue 11): one revolution of RK4.
fn bench_j2_apsides(c: &mut Criterion) {
    use arcc::dynamics::apsides_j2::published;
    // A 100 x 400 km, 30° orbit at its periapsis.
    let (rp, ra) = (6_478_137.0_f64, 6_778_137.0_f64);
    let vp = (2.0 * 3.986_004_418e14 * ra / (rp * (rp + ra))).sqrt();
    let (s, co) = 30f64.to_radians().sin_cos();
    c.bench_function("dynamics/j2_apsides_one_revolution", |b| {
        b.iter(|| {
            published(
                std::hint::black_box([rp, 0.0, 0.0]),
                [0.0, vp * co, vp * s],
                (100e3, 400e3),
                true,
            )
        })
    });
}

criterion_group!(benches, bench, bench_j2_apsides);
criterion_main!(benches);
