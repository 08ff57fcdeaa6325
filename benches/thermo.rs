//! Criterion benchmarks of the thermochemistry core (medians in docs/benchmarks.md).
//!
//! Run: `cargo bench --bench thermo -- --warm-up-time 1 --measurement-time 2`

use arcc::thermo::{
    equilibrium_hp, equilibrium_tp, h2_air_reactants, rocket_performance, RocketInput,
};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let air = h2_air_reactants(1.0).unwrap();
    let b0 = air.elements().unwrap();
    let h0 = air.enthalpy_j_kg(298.15).unwrap();
    // The warm start is a neighbouring solution (enthalpy +10 kJ/kg, pressure +2 %), as in a
    // time step of the engine model.
    let warm = equilibrium_hp(&b0, h0 + 1.0e4, 1.02e5, None).unwrap();
    c.bench_function("thermo/hp_h2_air_warm", |b| {
        b.iter(|| equilibrium_hp(black_box(&b0), black_box(h0), 1.0e5, Some(&warm)).unwrap())
    });
    c.bench_function("thermo/hp_h2_air_cold", |b| {
        b.iter(|| equilibrium_hp(black_box(&b0), black_box(h0), 1.0e5, None).unwrap())
    });
    c.bench_function("thermo/tp_h2_air_cold", |b| {
        b.iter(|| equilibrium_tp(black_box(&b0), black_box(2400.0), 1.0e5, None).unwrap())
    });
    let input = RocketInput::lox_lh2(100.0e5, 6.0, 50.0);
    c.bench_function("thermo/rocket_lox_lh2_of6_eps50", |b| {
        b.iter(|| rocket_performance(black_box(&input)).unwrap())
    });
}

criterion_group!(thermo, benches);
criterion_main!(thermo);
