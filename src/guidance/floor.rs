//! The engine's throttle floor in the guidance: no throttle command inside (0, τ_min).
//!
//! The engines hold a command below τ_min = pc_min/pc_max at τ_min
//! ([`crate::engine::throttle`]); the guidance reads τ_min (input `min_throttle`) and plans
//! around it, so the impulse it asks for is the impulse it gets:
//!
//! - [`respect_floor`] for any phase: a command in (0, τ_min) becomes τ_min from τ_min/2 up
//!   and 0 below (the nearer of the two impulses the engine can give);
//! - [`burn_end_throttle`] for the end of a burn: the last two steps are shaped so that the
//!   last one is never below τ_min, so the burn ends on its target to the estimate's accuracy.

/// The command nearest to `throttle` that the engine can run: 0, or at least `min_throttle`.
pub fn respect_floor(throttle: f64, min_throttle: f64) -> f64 {
    if throttle <= 0.0 || throttle >= min_throttle {
        throttle.max(0.0)
    } else if throttle >= 0.5 * min_throttle {
        min_throttle
    } else {
        0.0
    }
}

/// The throttle of a burn with `left_m_s` of speed still to gain after the step already
/// under way, at a base throttle `base` and a speed gain per step and unit throttle of
/// `dv_per_step_m_s` (m/s), with the engine's floor `min_throttle`.
///
/// In throttle-steps, n = left / dv_per_step:
/// - n ≥ base + τ_min: base (what is left after this step is at least one floor step);
/// - base < n < base + τ_min (the step before the last): n − τ_min when that is itself at
///   least τ_min, so the last step runs exactly at the floor, else n (finish now, at most
///   τ_min above base);
/// - τ_min ≤ n ≤ base: n (the last step);
/// - n < τ_min: [`respect_floor`] of n (the burn ends within half a floor step).
pub fn burn_end_throttle(base: f64, left_m_s: f64, dv_per_step_m_s: f64, min_throttle: f64) -> f64 {
    if dv_per_step_m_s <= 0.0 {
        return base;
    }
    let n = (left_m_s / dv_per_step_m_s).max(0.0);
    let t = if n >= base + min_throttle {
        base
    } else if n > base {
        if n - min_throttle >= min_throttle {
            n - min_throttle
        } else {
            n
        }
    } else {
        n
    };
    respect_floor(t.min(1.0), min_throttle)
}

/// The speed still to gain below which a burn ends because the engine cannot give it (m/s):
/// half a step at the floor, where [`burn_end_throttle`] commands 0.
pub fn floor_cutoff_dv_m_s(dv_per_step_m_s: f64, min_throttle: f64) -> f64 {
    0.5 * min_throttle * dv_per_step_m_s.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn never_inside_the_floor() {
        // Every (base, left) pair: the command is 0 or at least the floor.
        for i in 0..200 {
            for j in 0..50 {
                let left = i as f64 * 0.01;
                let base = 0.1 + j as f64 * 0.018;
                let t = burn_end_throttle(base, left, 1.0, 0.1);
                assert!(t == 0.0 || t >= 0.1 - 1e-15, "{base} {left} -> {t}");
            }
        }
    }

    #[test]
    fn the_last_two_steps_give_exactly_what_is_left() {
        // 1.05 throttle-steps left at base 1: this step 0.95, the last one 0.1 (the floor).
        let first = burn_end_throttle(1.0, 1.05, 1.0, 0.1);
        assert!((first - 0.95).abs() < 1e-12);
        let last = burn_end_throttle(1.0, 1.05 - first, 1.0, 0.1);
        assert!((last - 0.1).abs() < 1e-12);
        // 0.045 asked at a floor of 0.1: neither 0.045 nor 0.1; 0 (nearer to 0.045 than 0.1).
        assert_eq!(respect_floor(0.045, 0.1), 0.0);
        assert_eq!(respect_floor(0.06, 0.1), 0.1);
    }
}
