//! The throttle floor: one rule for every engine FMU (docs/interfaces.md, "Throttle floor").
//!
//! Throttle τ is chamber pressure over its maximum, pc = τ pc_max. The rockets run no lower
//! than pc_min, so the lowest running throttle is τ_min = pc_min / pc_max (0.1 for the
//! default 10 and 100 bar). The rule:
//!
//! - τ = 0: off;
//! - 0 < τ < τ_min: the engine runs at its minimum, pc = pc_min (it holds the floor: a command
//!   below it gives the thrust of τ_min, not less and not nothing);
//! - τ_min ≤ τ ≤ 1: pc = τ pc_max.
//!
//! Each engine publishes τ_min as its output `min_throttle`, and the guidance reads it (input
//! `min_throttle`) so that it never commands a throttle inside (0, τ_min)
//! ([`crate::guidance::floor`]).

/// The lowest running throttle, pc_min / pc_max.
pub fn min_throttle(chamber_pressure_min_pa: f64, chamber_pressure_max_pa: f64) -> f64 {
    chamber_pressure_min_pa / chamber_pressure_max_pa
}

/// The chamber pressure (Pa) at throttle `throttle` > 0 under the floor rule.
pub fn chamber_pressure_pa(
    throttle: f64,
    chamber_pressure_min_pa: f64,
    chamber_pressure_max_pa: f64,
) -> f64 {
    (throttle * chamber_pressure_max_pa).max(chamber_pressure_min_pa)
}
