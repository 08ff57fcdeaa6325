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

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let usage = "usage: engine_warm_steps MACH [N]";
    let arg = |i: usize| std::env::args().nth(i);
    let m0: f64 = arg(1).ok_or(usage)?.parse().map_err(|_| usage)?;
    let n: u32 = arg(2).map_or(Ok(200), |s| s.parse()).map_err(|_| usage)?;
    let engine = ArccEngine::new(ArccParams::DEFAULT)?;
    let mut warm = Warm::default();
    let mut sum = 0.0;
    for k in 0..=n {
        // Full throttle, O/F 6, φ 1, α 0.05 rad on q = 50 kPa (sea level below about M 0.3).
        let x = ArccInputs::full_throttle_on_q(m0 + 0.001 * f64::from(k), 50_000.0, 0.05)?;
        sum += engine.evaluate(&x, &mut warm)?.thrust_axial_n;
    }
    println!("{sum}");
    Ok(())
}
