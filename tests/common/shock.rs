//! The weak oblique-shock angle solved from the θ–β–M relation, for the tests that check the
//! engine's inlet against it.

/// The weak oblique-shock angle β (rad) for deflection `delta_rad` at `mach` in a gas of ratio
/// of specific heats `gamma`: NACA 1135 eq. 139 solved by bisection between the Mach angle and
/// 60°, to the last bit.
pub fn weak_shock_angle(mach: f64, delta_rad: f64, gamma: f64) -> f64 {
    let theta = |b: f64| {
        (2.0 / b.tan() * (mach * mach * b.sin().powi(2) - 1.0)
            / (mach * mach * (gamma + (2.0 * b).cos()) + 2.0))
            .atan()
    };
    let (mut lo, mut hi) = ((1.0 / mach).asin(), 60f64.to_radians());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if theta(mid) < delta_rad {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}
