//! Generalized one-dimensional flow: Shapiro's influence coefficients (A. H. Shapiro, *The
//! Dynamics and Thermodynamics of Compressible Fluid Flow*, vol. 1, 1953, ch. 8, Table 8.1),
//! in the form of the book's Table 2.4.1.1 (Yamanaka & Maita, eqs. 2.4.1.7–2.4.1.30).
//!
//! Six independent drivers act on a perfect gas of local γ and molar mass W along a duct
//! ([`Drivers`]): the area change dA/A, the heat-and-work term `(dQ − dWx + dH)/(cp T)`, the
//! friction-and-drag term `4f dx/D + dX/(½γpAM²) − 2y dm/m`, the mass injection dm/m, dW/W and
//! dγ/γ. Eight dependent logarithmic differentials follow linearly ([`Differentials`]). They
//! come from the book's working equations:
//!
//! * state `dp/p = dρ/ρ + dT/T − dW/W` (eq. 2.4.1.8);
//! * sound speed `2 da/a = dγ/γ + dT/T − dW/W` (eq. 2.4.1.10);
//! * Mach number `dM²/M² = 2 dV/V − 2 da/a` (eq. 2.4.1.12);
//! * continuity `dm/m = dρ/ρ + dA/A + dV/V` (eq. 2.4.1.14);
//! * energy `(dQ − dWx + dH)/(cp T) = dT/T + (γ−1)M² dV/V` (eq. 2.4.1.23; the excerpt's
//!   "(γ−1)/γ·M² dV²/V²" is a transcription slip for `(γ−1)/2·M² dV²/V²`);
//! * momentum `dp/p + γM² dV/V + (γM²/2)·friction + γM² dm/m = 0` (eq. 2.4.1.28, with the
//!   `−2y dm/m` of the injected stream's forward velocity carried inside the friction term);
//! * impulse `dI/I = dA/A + dp/p + γM²/(1+γM²)(dM²/M² + dγ/γ)` (eq. 2.4.1.30);
//! * entropy `ds/cp = dT/T − ((γ−1)/γ) dp/p` (eq. 2.4.1.6, the gas's own entropy at fixed
//!   composition).
//!
//! Solving them gives the table below; with `D = 1 − M²`, `k = γM²`, `ψ = 1 + (γ−1)/2 M²`,
//! `n = (γ−1)M²`, each entry is the coefficient of the column's driver:
//!
//! | dX/X   | dA/A     | heat    | friction    | dm/m          | dW/W      | dγ/γ |
//! |--------|----------|---------|-------------|---------------|-----------|------|
//! | dM²/M² | −2ψ/D    | (1+k)/D | kψ/D        | 2ψ(1+k)/D     | −(1+k)/D  | −1   |
//! | dV/V   | −1/D     | 1/D     | k/(2D)      | (1+k)/D       | −1/D      | 0    |
//! | da/a   | n/(2D)   | (1−k)/(2D) | −kn/(4D) | −n(1+k)/(2D)  | −(1−k)/(2D) | ½  |
//! | dρ/ρ   | M²/D     | −1/D    | −k/(2D)     | −(γ+1)M²/D    | 1/D       | 0    |
//! | dp/p   | k/D      | −k/D    | −k(1+n)/(2D)| −2kψ/D        | k/D       | 0    |
//! | dT/T   | n/D      | (1−k)/D | −kn/(2D)    | −n(1+k)/D     | n/D       | 0    |
//! | dI/I   | 1/(1+k)  | 0       | −k/(2(1+k)) | 0             | 0         | 0    |
//! | ds/cp  | 0        | 1       | n/2         | n             | 0         | 0    |
//!
//! These are Shapiro's Table 8.1 entries, except that his heat column multiplies dT0/T0 and
//! ours the book's `(dQ − dWx + dH)/(cp T) = ψ dT0/T0` (constant cp), so our heat column is his
//! divided by ψ. The `(1 − M²)` denominators make M = 1 a singular point: the coefficients are
//! infinite there (IEEE `inf`/NaN), and a flow driven toward it chokes
//! ([`crate::gasdynamics`]'s duct integrator stops before it).
//!
//! ```
//! use arcc::gasdynamics::{influence, Drivers};
//! // A converging subsonic duct accelerates the flow: dM²/M² = −2ψ/(1−M²) dA/A.
//! let d = influence(0.5, 1.4, &Drivers { area: -0.01, ..Drivers::default() });
//! assert!((d.mach2 - 2.0 * 1.05 * 0.01 / 0.75).abs() < 1e-15);
//! ```

use serde::Serialize;

/// The independent drivers of a step of generalized 1-D flow (each a differential, per step
/// or, in the duct integrator, per metre of x).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Drivers {
    /// Area change dA/A.
    pub area: f64,
    /// Heat, work and reaction, `(dQ − dWx + dH)/(cp T)` (eqs. 2.4.1.22–23).
    pub heat: f64,
    /// Wall friction and drag, `4f dx/D + dX/(½γpAM²) − 2y dm/m` (eq. 2.4.1.28; `y` the
    /// injected stream's forward velocity over V).
    pub friction: f64,
    /// Mass injection dm/m.
    pub mass: f64,
    /// Molar-mass change dW/W.
    pub molecular_weight: f64,
    /// Change of the ratio of specific heats dγ/γ.
    pub gamma: f64,
}

/// The dependent logarithmic differentials dX/X of a step (entropy as ds/cp).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Differentials {
    /// dM²/M².
    pub mach2: f64,
    /// dV/V.
    pub velocity: f64,
    /// da/a.
    pub sound_speed: f64,
    /// dρ/ρ.
    pub density: f64,
    /// dp/p.
    pub pressure: f64,
    /// dT/T.
    pub temperature: f64,
    /// dI/I, the impulse function `I = pA(1 + γM²)` (eq. 2.4.1.4).
    pub impulse: f64,
    /// ds/cp.
    pub entropy_cp: f64,
}

/// One row of the table: the coefficients of (dA/A, heat, friction, dm/m, dW/W, dγ/γ).
pub type Row = [f64; 6];

/// Shapiro's influence coefficients at one Mach number and γ (the table of the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct InfluenceCoefficients {
    /// Row of dM²/M².
    pub mach2: Row,
    /// Row of dV/V.
    pub velocity: Row,
    /// Row of da/a.
    pub sound_speed: Row,
    /// Row of dρ/ρ.
    pub density: Row,
    /// Row of dp/p.
    pub pressure: Row,
    /// Row of dT/T.
    pub temperature: Row,
    /// Row of dI/I.
    pub impulse: Row,
    /// Row of ds/cp.
    pub entropy_cp: Row,
}

impl InfluenceCoefficients {
    /// The table at `mach` for `gamma` (Shapiro 1953, Table 8.1; book Table 2.4.1.1).
    pub fn at(mach: f64, gamma: f64) -> Self {
        let g = gamma;
        let m2 = mach * mach;
        let d = 1.0 - m2;
        let k = g * m2;
        let n = (g - 1.0) * m2;
        let psi = 1.0 + 0.5 * n;
        InfluenceCoefficients {
            mach2: [
                -2.0 * psi / d,
                (1.0 + k) / d,
                k * psi / d,
                2.0 * psi * (1.0 + k) / d,
                -(1.0 + k) / d,
                -1.0,
            ],
            velocity: [-1.0 / d, 1.0 / d, 0.5 * k / d, (1.0 + k) / d, -1.0 / d, 0.0],
            sound_speed: [
                0.5 * n / d,
                0.5 * (1.0 - k) / d,
                -0.25 * k * n / d,
                -0.5 * n * (1.0 + k) / d,
                -0.5 * (1.0 - k) / d,
                0.5,
            ],
            density: [
                m2 / d,
                -1.0 / d,
                -0.5 * k / d,
                -(g + 1.0) * m2 / d,
                1.0 / d,
                0.0,
            ],
            pressure: [
                k / d,
                -k / d,
                -0.5 * k * (1.0 + n) / d,
                -2.0 * k * psi / d,
                k / d,
                0.0,
            ],
            temperature: [
                n / d,
                (1.0 - k) / d,
                -0.5 * k * n / d,
                -n * (1.0 + k) / d,
                n / d,
                0.0,
            ],
            impulse: [1.0 / (1.0 + k), 0.0, -0.5 * k / (1.0 + k), 0.0, 0.0, 0.0],
            entropy_cp: [0.0, 1.0, 0.5 * n, n, 0.0, 0.0],
        }
    }

    /// The table times `(1 − M²)`: finite at `M = 1`, where the singular rows keep their
    /// numerators (the rows of dI/I and ds/cp, and the dγ/γ entries, vanish there). The duct
    /// integrator uses it to approach the sonic point with M² as the independent variable.
    pub fn times_one_minus_m2(mach: f64, gamma: f64) -> Self {
        let g = gamma;
        let m2 = mach * mach;
        let d = 1.0 - m2;
        let k = g * m2;
        let n = (g - 1.0) * m2;
        let psi = 1.0 + 0.5 * n;
        InfluenceCoefficients {
            mach2: [
                -2.0 * psi,
                1.0 + k,
                k * psi,
                2.0 * psi * (1.0 + k),
                -(1.0 + k),
                -d,
            ],
            velocity: [-1.0, 1.0, 0.5 * k, 1.0 + k, -1.0, 0.0],
            sound_speed: [
                0.5 * n,
                0.5 * (1.0 - k),
                -0.25 * k * n,
                -0.5 * n * (1.0 + k),
                -0.5 * (1.0 - k),
                0.5 * d,
            ],
            density: [m2, -1.0, -0.5 * k, -(g + 1.0) * m2, 1.0, 0.0],
            pressure: [k, -k, -0.5 * k * (1.0 + n), -2.0 * k * psi, k, 0.0],
            temperature: [n, 1.0 - k, -0.5 * k * n, -n * (1.0 + k), n, 0.0],
            impulse: [d / (1.0 + k), 0.0, -0.5 * k * d / (1.0 + k), 0.0, 0.0, 0.0],
            entropy_cp: [0.0, d, 0.5 * n * d, n * d, 0.0, 0.0],
        }
    }

    /// The differentials of the drivers `d` under this table.
    pub fn apply(&self, d: &Drivers) -> Differentials {
        Differentials {
            mach2: dot(&self.mach2, d),
            velocity: dot(&self.velocity, d),
            sound_speed: dot(&self.sound_speed, d),
            density: dot(&self.density, d),
            pressure: dot(&self.pressure, d),
            temperature: dot(&self.temperature, d),
            impulse: dot(&self.impulse, d),
            entropy_cp: dot(&self.entropy_cp, d),
        }
    }
}

fn dot(row: &Row, d: &Drivers) -> f64 {
    row[0] * d.area
        + row[1] * d.heat
        + row[2] * d.friction
        + row[3] * d.mass
        + row[4] * d.molecular_weight
        + row[5] * d.gamma
}

/// The dependent differentials of a step of generalized 1-D flow at `mach` and `gamma` under
/// the drivers `d` (the influence-coefficient table times the drivers).
pub fn influence(mach: f64, gamma: f64, d: &Drivers) -> Differentials {
    InfluenceCoefficients::at(mach, gamma).apply(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_satisfy_the_working_equations() {
        // Each driver alone, at several Mach numbers: the eight equations of the module doc.
        for &m in &[0.3, 0.8, 1.3, 4.0] {
            let g = 1.3;
            for j in 0..6 {
                let mut v = [0.0; 6];
                v[j] = 1.0;
                let dr = Drivers {
                    area: v[0],
                    heat: v[1],
                    friction: v[2],
                    mass: v[3],
                    molecular_weight: v[4],
                    gamma: v[5],
                };
                let x = influence(m, g, &dr);
                let (m2, k) = (m * m, g * m * m);
                let eqs = [
                    x.pressure - (x.density + x.temperature - dr.molecular_weight),
                    2.0 * x.sound_speed - (dr.gamma + x.temperature - dr.molecular_weight),
                    x.mach2 - 2.0 * (x.velocity - x.sound_speed),
                    dr.mass - (x.density + dr.area + x.velocity),
                    dr.heat - (x.temperature + (g - 1.0) * m2 * x.velocity),
                    x.pressure + k * x.velocity + 0.5 * k * dr.friction + k * dr.mass,
                    x.impulse - (dr.area + x.pressure + k / (1.0 + k) * (x.mach2 + dr.gamma)),
                    x.entropy_cp - (x.temperature - (g - 1.0) / g * x.pressure),
                ];
                let num = InfluenceCoefficients::times_one_minus_m2(m, g).apply(&dr);
                let d = 1.0 - m2;
                for (a, b) in [
                    (num.mach2, x.mach2),
                    (num.pressure, x.pressure),
                    (num.impulse, x.impulse),
                ] {
                    assert!(
                        (a - d * b).abs() < 1e-13 * (1.0 + a.abs()),
                        "M {m} driver {j}"
                    );
                }
                for (i, e) in eqs.iter().enumerate() {
                    // The coefficients are O(10) at these Mach numbers: a few ulps of that.
                    assert!(e.abs() < 1e-13, "M {m} driver {j} equation {i}: {e}");
                }
            }
        }
    }
}
