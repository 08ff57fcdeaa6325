//! Cost of one aerodynamic evaluation of the default vehicle, in each regime and in the two
//! blends (where two regime solutions are evaluated), with the jet interference on.

use arcc::aero::{Aerodynamics, FlightCondition, Vehicle};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn bench_aero(c: &mut Criterion) {
    let aero = Aerodynamics::new(Vehicle::default()).unwrap();
    for (name, mach) in [
        ("aero_subsonic_m0.5", 0.5),
        ("aero_transonic_m1.0", 1.0),
        ("aero_supersonic_m2", 2.0),
        ("aero_blend_m5", 5.0),
        ("aero_hypersonic_m10", 10.0),
    ] {
        let cond = FlightCondition {
            mach,
            alpha_rad: 0.1,
            elevon_rad: -0.05,
            ambient_temperature_k: 220.0,
            reynolds_number: 2e8,
            nozzle_exit_pressure_ratio: 2.0,
            nozzle_exit_mach: 3.0,
        };
        c.bench_function(name, |b| b.iter(|| aero.evaluate(black_box(&cond))));
    }
}

criterion_group!(benches, bench_aero);
criterion_main!(benches);
