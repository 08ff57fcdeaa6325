//! The lowest and highest altitude of an orbit under J2: the periapsis and apoapsis in the
//! sense a user means them.
//!
//! Osculating elements (`orbit.rs`) describe the Kepler conic tangent to the state; under J2
//! the osculating periapsis of a low orbit swings by several km around the orbit (issue 11:
//! 92.0–104.1 km for a 100 × 400 km insertion). What decides whether an orbit stays up is its
//! lowest point. [`j2_apsides`] therefore propagates the state one osculating period with
//! point mass + J2 (no drag, no Earth surface: the free orbit) and returns the smallest and
//! largest radius over that revolution, each minus the equatorial radius, the same altitude
//! convention as the osculating apsides.
//!
//! Method: classical fourth-order Runge–Kutta with [`STEPS_PER_REVOLUTION`] steps (about 85 s
//! for a 90-minute orbit), and the extremes refined by the parabola through the three samples
//! around each sampled extreme. Against the same propagation at 32× the steps the extremes
//! agree to under 50 m (tested below), far inside the km that matter for orbit decay.
//! J2 short-period motion repeats with the orbit, and its secular drift over one revolution
//! (the apsidal line turns by about 0.7° for a 100 × 400 km, 30° orbit) moves the extremes by
//! metres, so one revolution gives the lowest altitude of the next several.

use super::earth::{EQUATORIAL_RADIUS_M, GM_M3_S2};
use super::gravity::acceleration;
use nalgebra::Vector3;

/// RK4 steps over one revolution: 64 keeps the extremes within 50 m of a converged
/// propagation (test `extremes_are_converged`; measured 20 m) at 256 gravity evaluations.
pub const STEPS_PER_REVOLUTION: usize = 64;

/// Lowest and highest altitude above the equatorial radius over one revolution (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct J2Apsides {
    /// Lowest altitude over the revolution (m).
    pub periapsis_altitude_m: f64,
    /// Highest altitude over the revolution (m).
    pub apoapsis_altitude_m: f64,
}

/// Osculating periapsis altitude (m) at or below which [`published`] does not propagate: the
/// orbit meets the Earth, so it has no lowest altitude to keep up, and the cost (one
/// revolution, 256 gravity evaluations) stays off the ascent burn.
pub const PROPAGATE_ABOVE_PERIAPSIS_M: f64 = 0.0;

/// What vehicle_dynamics publishes as `j2_periapsis_altitude_m` and
/// `j2_apoapsis_altitude_m`: the J2 apsides of the ECI state (r, v) (m, m/s) when J2 is on, the orbit is closed and
/// its osculating periapsis altitude `osculating.0` is above
/// [`PROPAGATE_ABOVE_PERIAPSIS_M`]; otherwise the osculating apsides `osculating` (periapsis,
/// apoapsis), which are exact without J2.
pub fn published(r: [f64; 3], v: [f64; 3], osculating: (f64, f64), j2_enabled: bool) -> J2Apsides {
    let osc = J2Apsides {
        periapsis_altitude_m: osculating.0,
        apoapsis_altitude_m: osculating.1,
    };
    if !j2_enabled || osculating.0 <= PROPAGATE_ABOVE_PERIAPSIS_M {
        return osc;
    }
    j2_apsides(&Vector3::from(r), &Vector3::from(v)).unwrap_or(osc)
}

/// Relative change of the orbit's energy (kinetic plus point-mass and J2 potential) or of its
/// polar angular momentum h_z (over |h|) within which [`FreeOrbit::published`] keeps the J2
/// apsides it propagated last. Both are constants of the free motion in the axisymmetric J2
/// field (Vallado, *Fundamentals of Astrodynamics and Applications*, 4th ed., §9.6), so a
/// state that keeps them is on the same free orbit, whose lowest and highest altitude over
/// the next revolution differ from the last propagation's only by the secular drift over the
/// time between (metres per revolution) and the method's 20 m. 1e-8 of the energy is 7 cm of
/// semi-major axis for a 100 × 400 km orbit (ΔE/E = −Δa/a), and 1e-8 of h_z a like change of
/// the orbit's shape: far below the method's error. Thrust changes them at once (1 mm/s is
/// 3e-7 of the energy), so a burn recomputes at every output; the drag of the coast above
/// 100 km recomputes every few seconds of flight.
pub const SAME_FREE_ORBIT_REL: f64 = 1e-8;

/// [`published`] with the last propagation kept while the orbit stays the same free orbit
/// ([`SAME_FREE_ORBIT_REL`]): one revolution of 256 gravity evaluations per output made the
/// coast to apoapsis (130 000 macro steps) cost about 1.3 s of an ascent's 7 s. The kept
/// value is a cache, not state: two `FreeOrbit`s always compare equal.
#[derive(Clone, Copy, Debug, Default)]
pub struct FreeOrbit {
    /// Energy (J/kg), h_z and |h| (m²/s) of the state propagated last, and its apsides.
    last: Option<(f64, f64, f64, J2Apsides)>,
}

impl PartialEq for FreeOrbit {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl FreeOrbit {
    /// [`published`] for the state (r, v), reusing the last propagation when the orbit is
    /// the same free orbit.
    pub fn published(
        &mut self,
        r: [f64; 3],
        v: [f64; 3],
        osculating: (f64, f64),
        j2_enabled: bool,
    ) -> J2Apsides {
        if !j2_enabled || osculating.0 <= PROPAGATE_ABOVE_PERIAPSIS_M {
            self.last = None;
            return published(r, v, osculating, j2_enabled);
        }
        let (rv, vv) = (Vector3::from(r), Vector3::from(v));
        let energy = 0.5 * vv.norm_squared() + super::gravity::potential(&rv, true);
        let h = rv.cross(&vv);
        if let Some((e0, hz0, hn0, kept)) = self.last {
            let tol = SAME_FREE_ORBIT_REL;
            if (energy - e0).abs() <= tol * e0.abs() && (h.z - hz0).abs() <= tol * hn0 {
                return kept;
            }
        }
        let apsides = published(r, v, osculating, j2_enabled);
        self.last = Some((energy, h.z, h.norm(), apsides));
        apsides
    }
}

/// The J2 apsides of the state (r, v) (ECI, m and m/s), or `None` for an open orbit (no
/// revolution to propagate).
pub fn j2_apsides(r: &Vector3<f64>, v: &Vector3<f64>) -> Option<J2Apsides> {
    j2_apsides_with_steps(r, v, STEPS_PER_REVOLUTION)
}

/// [`j2_apsides`] with `steps` RK4 steps per revolution.
pub fn j2_apsides_with_steps(
    r: &Vector3<f64>,
    v: &Vector3<f64>,
    steps: usize,
) -> Option<J2Apsides> {
    let energy = 0.5 * v.norm_squared() - GM_M3_S2 / r.norm();
    if energy.is_nan() || energy >= 0.0 || steps < 3 {
        return None;
    }
    let a = -GM_M3_S2 / (2.0 * energy);
    let period = std::f64::consts::TAU * (a * a * a / GM_M3_S2).sqrt();
    let h = period / steps as f64;
    let (mut x, mut u) = (*r, *v);
    // The extremes so far with their neighbours: (before, at, after) radii.
    let r0 = x.norm();
    let mut low = Extreme::new(r0);
    let mut high = Extreme::new(r0);
    for _ in 0..steps {
        (x, u) = free_step(&x, &u, h);
        let rn = x.norm();
        low.push(rn, |a, b| a < b);
        high.push(rn, |a, b| a > b);
    }
    Some(J2Apsides {
        periapsis_altitude_m: low.refined() - EQUATORIAL_RADIUS_M,
        apoapsis_altitude_m: high.refined() - EQUATORIAL_RADIUS_M,
    })
}

/// One classical RK4 step of `h` seconds of the free orbit, (x, u)' = (u, g(x)) with point
/// mass + J2 gravity: the new position and velocity.
fn free_step(x: &Vector3<f64>, u: &Vector3<f64>, h: f64) -> (Vector3<f64>, Vector3<f64>) {
    let f = |x: &Vector3<f64>| acceleration(x, true);
    let k1x = *u;
    let k1u = f(x);
    let k2x = u + k1u * (0.5 * h);
    let k2u = f(&(x + k1x * (0.5 * h)));
    let k3x = u + k2u * (0.5 * h);
    let k3u = f(&(x + k2x * (0.5 * h)));
    let k4x = u + k3u * h;
    let k4u = f(&(x + k3x * h));
    (
        x + (k1x + k2x * 2.0 + k3x * 2.0 + k4x) * (h / 6.0),
        u + (k1u + k2u * 2.0 + k3u * 2.0 + k4u) * (h / 6.0),
    )
}

/// A running extreme of the sampled radii with the samples either side of it.
struct Extreme {
    before: Option<f64>,
    at: f64,
    after: Option<f64>,
    last: f64,
    fresh: bool,
}

impl Extreme {
    fn new(r: f64) -> Self {
        Self {
            before: None,
            at: r,
            after: None,
            last: r,
            fresh: false,
        }
    }

    fn push(&mut self, r: f64, better: impl Fn(f64, f64) -> bool) {
        if self.fresh {
            self.after = Some(r);
            self.fresh = false;
        }
        if better(r, self.at) {
            self.before = Some(self.last);
            self.at = r;
            self.after = None;
            self.fresh = true;
        }
        self.last = r;
    }

    /// The vertex of the parabola through the extreme and its neighbours (the sample itself
    /// at either end of the revolution).
    fn refined(&self) -> f64 {
        let (Some(a), Some(c)) = (self.before, self.after) else {
            return self.at;
        };
        let b = self.at;
        let den = a - 2.0 * b + c;
        if den == 0.0 {
            return b;
        }
        // Vertex of the parabola through (−1, a), (0, b), (1, c).
        let t = 0.5 * (a - c) / den;
        b - 0.25 * (a - c) * t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(rp_alt_m: f64, ra_alt_m: f64, incl_rad: f64) -> (Vector3<f64>, Vector3<f64>) {
        // At periapsis on the x axis, velocity in the plane inclined by incl about x.
        let (rp, ra) = (
            EQUATORIAL_RADIUS_M + rp_alt_m,
            EQUATORIAL_RADIUS_M + ra_alt_m,
        );
        let vp = (2.0 * GM_M3_S2 * ra / (rp * (rp + ra))).sqrt();
        let (s, c) = incl_rad.sin_cos();
        (
            Vector3::new(rp, 0.0, 0.0),
            Vector3::new(0.0, vp * c, vp * s),
        )
    }

    /// `n` RK4 steps of `h` seconds of the free orbit from (r, v).
    fn coast(r: Vector3<f64>, v: Vector3<f64>, h: f64, n: usize) -> (Vector3<f64>, Vector3<f64>) {
        (0..n).fold((r, v), |(x, u), _| free_step(&x, &u, h))
    }

    #[test]
    fn free_orbit_keeps_its_apsides_and_recomputes_after_a_burn() {
        let (r, v) = state(100e3, 400e3, 30f64.to_radians());
        let osc = (100e3, 400e3);
        let mut cache = FreeOrbit::default();
        let first = cache.published(r.into(), v.into(), osc, true);
        // 200 s later on the free orbit (0.02 s steps): energy and h_z kept to 1e-8, so the
        // kept value is returned, and it is within the method's 50 m of a fresh propagation.
        let (r1, v1) = coast(r, v, 0.02, 10_000);
        let kept = cache.published(r1.into(), v1.into(), osc, true);
        assert_eq!(kept, first);
        let fresh = published(r1.into(), v1.into(), osc, true);
        assert!((fresh.periapsis_altitude_m - kept.periapsis_altitude_m).abs() < 50.0);
        assert!((fresh.apoapsis_altitude_m - kept.apoapsis_altitude_m).abs() < 50.0);
        // A burn of 1 mm/s along the velocity changes the energy by v Δv ≈ 8 J/kg, about
        // 3e-7 of it: propagated again.
        let burned = v1 + v1.normalize() * 1e-3;
        let after = cache.published(r1.into(), burned.into(), osc, true);
        assert_eq!(after, published(r1.into(), burned.into(), osc, true));
        assert_ne!(after, first);
    }

    #[test]
    fn extremes_are_converged() {
        // 64 steps against 2048: within 50 m (the refinement's and RK4's error together);
        // printed for the record.
        let (r, v) = state(100e3, 400e3, 30f64.to_radians());
        let a = j2_apsides(&r, &v).unwrap();
        let b = j2_apsides_with_steps(&r, &v, 2048).unwrap();
        println!("{a:?} against {b:?}");
        assert!(
            (a.periapsis_altitude_m - b.periapsis_altitude_m).abs() < 50.0,
            "{a:?} {b:?}"
        );
        assert!(
            (a.apoapsis_altitude_m - b.apoapsis_altitude_m).abs() < 50.0,
            "{a:?} {b:?}"
        );
    }

    #[test]
    fn equatorial_circle_sits_at_its_radius() {
        // An equatorial orbit started at the J2 circular speed sqrt(μ/r (1 + 1.5 J2 (R/r)²))
        // stays circular: both extremes at the start altitude within 50 m (RK4's truncation
        // at 64 steps, as above).
        let r0 = EQUATORIAL_RADIUS_M + 300e3;
        let j = super::super::earth::J2 * (EQUATORIAL_RADIUS_M / r0).powi(2);
        let vc = (GM_M3_S2 / r0 * (1.0 + 1.5 * j)).sqrt();
        let a = j2_apsides(&Vector3::new(r0, 0.0, 0.0), &Vector3::new(0.0, vc, 0.0)).unwrap();
        assert!((a.periapsis_altitude_m - 300e3).abs() < 50.0, "{a:?}");
        assert!((a.apoapsis_altitude_m - 300e3).abs() < 50.0, "{a:?}");
    }

    #[test]
    fn open_orbit_has_none() {
        let r = Vector3::new(EQUATORIAL_RADIUS_M + 200e3, 0.0, 0.0);
        assert!(j2_apsides(&r, &Vector3::new(0.0, 12e3, 0.0)).is_none());
    }
}
