//! The ARCC engine's inputs at a free-stream state, for the engine's validation tests.

use arcc::engine::arcc::ArccInputs;

/// Full throttle, O/F 6, duct φ 1 and α 0 at Mach `mach`, ambient `p_pa` and `t_k`.
pub fn inputs(mach: f64, p_pa: f64, t_k: f64) -> ArccInputs {
    ArccInputs {
        mach,
        ambient_pressure_pa: p_pa,
        ambient_temperature_k: t_k,
        alpha_rad: 0.0,
        throttle: 1.0,
        mixture_ratio: 6.0,
        duct_equivalence_ratio: 1.0,
    }
}
