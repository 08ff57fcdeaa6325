//! Cost of one USSA 1976 evaluation: below 86 km (closed form) and above (table lookup).

use arcc::atmosphere::{ussa1976, ussa1976_extended};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn bench_atmosphere(c: &mut Criterion) {
    // Build the upper table outside the measurement.
    let _ = ussa1976(500_000.0);
    c.bench_function("ussa1976_lower_25km", |b| {
        b.iter(|| ussa1976(black_box(25_000.0)))
    });
    c.bench_function("ussa1976_lower_sweep_0_86km", |b| {
        let mut z_m = 0.0;
        b.iter(|| {
            z_m = if z_m >= 86_000.0 { 0.0 } else { z_m + 997.0 };
            ussa1976(black_box(z_m))
        })
    });
    c.bench_function("ussa1976_upper_400km", |b| {
        b.iter(|| ussa1976(black_box(400_000.0)))
    });
    c.bench_function("ussa1976_upper_sweep_86_1000km", |b| {
        let mut z_m = 86_000.0;
        b.iter(|| {
            z_m = if z_m >= 1_000_000.0 {
                86_000.0
            } else {
                z_m + 9_973.0
            };
            ussa1976(black_box(z_m))
        })
    });
    c.bench_function("ussa1976_extended_2000km", |b| {
        b.iter(|| ussa1976_extended(black_box(2_000_000.0)))
    });
}

criterion_group!(benches, bench_atmosphere);
criterion_main!(benches);
