//! The instruction-count probe of docs/benchmarks.md: `N` + 1 evaluations of the ARCC engine
//! along q = 50 kPa from Mach `M`, 0.001 apart in Mach (a 0.02 s macro step of the climb),
//! each warm from the one before, as the FMU steps it. Prints the sum of the thrusts (a
//! check that two builds compute the same). A warm evaluation's cost is the difference of
//! two runs under callgrind over the difference of their `N`:
//!
//! ```sh
//! cargo build --release --example engine_warm_steps
//! valgrind --tool=callgrind target/release/examples/engine_warm_steps 4.0 100
//! valgrind --tool=callgrind target/release/examples/engine_warm_steps 4.0 300
//! ```

use arcc::engine::arcc::{ArccInputs, Warm};
use arcc::engine::{ArccEngine, ArccParams};
/// Full throttle, O/F 6, φ 1, α 0.05 rad on q = 50 kPa at `mach` (sea level below M 0.3).
fn state(mach: f64) -> ArccInputs {
    let h = arcc::atmosphere::altitude_for_dynamic_pressure(mach, 50_000.0)
        .unwrap_or(0.0)
        .max(0.0);
    let atm = arcc::atmosphere::ussa1976(h).unwrap();
    ArccInputs {
        mach,
        ambient_pressure_pa: atm.pressure_pa,
        ambient_temperature_k: atm.temperature_k,
        alpha_rad: 0.05,
        throttle: 1.0,
        mixture_ratio: 6.0,
        duct_equivalence_ratio: 1.0,
    }
}
fn main() {
    let m0: f64 = std::env::args().nth(1).unwrap().parse().unwrap();
    let n: usize = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(200);
    let engine = ArccEngine::new(ArccParams::DEFAULT).unwrap();
    let mut w = Warm::default();
    let mut sum = 0.0;
    for k in 0..=n {
        let o = engine
            .evaluate(&state(m0 + 0.001 * k as f64), &mut w)
            .unwrap();
        sum += o.thrust_axial_n;
    }
    println!("{sum}");
}
