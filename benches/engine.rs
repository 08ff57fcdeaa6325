//! Criterion benchmarks of the ARCC engine core: one full evaluation at ascent states along
//! q = 50 kPa (medians in docs/benchmarks.md).
//!
//! - `cold`: a fresh warm state each call (no previous phase, no equilibrium to start from);
//! - `warm`: the state the FMU carries in after two macro steps (Mach 0.002 and 0.001 lower,
//!   a 0.02 s step of a vehicle accelerating at 5 g being 0.001 in Mach): the previous
//!   unknowns, slopes and equilibria, and the extrapolation of the last two unknowns. Until
//!   2026-12-15 it was the state after one step, without the extrapolation, which a running
//!   FMU has from its third step on.
//!
//! Run: `cargo bench --bench engine -- --warm-up-time 1 --measurement-time 3`

use arcc::engine::arcc::{ArccInputs, Warm};
use arcc::engine::{ArccEngine, ArccParams};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn state(mach: f64) -> ArccInputs {
    ArccInputs::full_throttle_on_q(mach, 50_000.0, 0.05).unwrap()
}

fn benches(c: &mut Criterion) {
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    for (name, mach) in [
        ("ejector_m0", 0.0),
        ("ram_m2", 2.0),
        ("ram_m4", 4.0),
        ("scram_m8", 8.0),
        ("rocket_vacuum", 25.0),
    ] {
        let x = if mach > 20.0 {
            ArccInputs {
                ambient_pressure_pa: 0.0,
                ambient_temperature_k: 200.0,
                ..state(8.0)
            }
        } else {
            state(mach)
        };
        c.bench_function(&format!("engine/{name}/cold"), |b| {
            b.iter(|| {
                engine
                    .evaluate(black_box(&x), &mut Warm::default())
                    .unwrap()
            })
        });
        let mut previous = Warm::default();
        for dm in [0.002, 0.001] {
            let before = ArccInputs {
                mach: (x.mach - dm).max(0.0),
                ..x
            };
            engine.evaluate(&before, &mut previous).unwrap();
        }
        c.bench_function(&format!("engine/{name}/warm"), |b| {
            b.iter(|| {
                let mut w = previous.clone();
                engine.evaluate(black_box(&x), &mut w).unwrap()
            })
        });
    }
    c.bench_function("engine/build_table", |b| {
        b.iter(|| ArccEngine::new(black_box(ArccParams::DEFAULT)).unwrap())
    });
}

criterion_group!(engine, benches);
criterion_main!(engine);
