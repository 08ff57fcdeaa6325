//! Guidance benchmarks: one guidance step (rocket ascent, with its steering solution; and
//! constant-q), and the steering solution itself (one Newton iteration, and converged).
//! Goals from issue 6: a step under 2 µs, a steering iteration under 20 µs.

use arcc::constants::G0_M_S2;
use arcc::guidance::conic::PlanarState;
use arcc::guidance::phases::burnout_target;
use arcc::guidance::steering::{self, ThrustProfile};
use arcc::guidance::{Guidance, GuidanceInputs, GuidanceParams, Phase};
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use std::hint::black_box;

/// A state in the rocket ascent: 40 km, 2000 m/s Earth-relative, climbing at 15°.
fn ascent_inputs() -> GuidanceInputs {
    let r = 6_378_137.0 + 40e3;
    let (s, c) = 15f64.to_radians().sin_cos();
    GuidanceInputs {
        altitude_m: 40e3,
        speed_m_s: 2000.0,
        flight_path_angle_rad: 15f64.to_radians(),
        pitch_rad: 16f64.to_radians(),
        pitch_rate_rad_s: 0.0003,
        mach: 6.7,
        dynamic_pressure_pa: 8000.0,
        ambient_temperature_k: 250.0,
        mass_kg: 180e3,
        position_eci_x_m: r,
        velocity_eci_x_m_s: 2000.0 * s,
        velocity_eci_y_m_s: 2000.0 * c + 400.0,
        on_ground: false,
        specific_impulse_s: 440.0,
        thrust_axial_n: 5.15e6,
        ..GuidanceInputs::default()
    }
}

fn bench(c: &mut Criterion) {
    let inp = ascent_inputs();
    let mut g = Guidance::new(GuidanceParams::default()).unwrap();
    g.step(&inp, 0.0, 0.1).unwrap();
    assert_eq!(g.phase, Phase::RocketAscent);
    c.bench_function("guidance step (rocket ascent, steering re-solved)", |b| {
        b.iter_batched(
            || g.clone(),
            |mut g| black_box(g.step(black_box(&inp), 0.1, 0.1).unwrap()),
            BatchSize::SmallInput,
        )
    });

    let q_inp = GuidanceInputs {
        altitude_m: 15e3,
        speed_m_s: 700.0,
        flight_path_angle_rad: 0.3,
        mach: 2.4,
        dynamic_pressure_pa: 50e3,
        ambient_temperature_k: 216.65,
        ..inp
    };
    let mut gq = Guidance::new(GuidanceParams::default()).unwrap();
    gq.step(&q_inp, 0.0, 0.1).unwrap();
    assert_eq!(gq.phase, Phase::ConstantQ);
    c.bench_function("guidance step (constant q)", |b| {
        b.iter_batched(
            || gq.clone(),
            |mut g| black_box(g.step(black_box(&q_inp), 0.1, 0.1).unwrap()),
            BatchSize::SmallInput,
        )
    });

    let state = PlanarState {
        r_m: 6_378_137.0 + 40e3,
        v_r_m_s: 520.0,
        v_t_m_s: 2330.0,
    };
    let target = burnout_target(&GuidanceParams::default());
    let thrust = ThrustProfile {
        a0_m_s2: 5.15e6 / 180e3,
        exhaust_speed_m_s: 440.0 * G0_M_S2,
        a_max_m_s2: 4.0 * G0_M_S2,
    };
    let converged = steering::solve(&state, &target, &thrust, 200.0, 20);
    c.bench_function("steering: one Newton iteration", |b| {
        b.iter(|| {
            black_box(steering::solve(
                black_box(&state),
                &target,
                &thrust,
                converged.t_go_s + 1.0,
                1,
            ))
        })
    });
    c.bench_function("steering: full solution from a cold guess", |b| {
        b.iter(|| {
            black_box(steering::solve(
                black_box(&state),
                &target,
                &thrust,
                200.0,
                20,
            ))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
