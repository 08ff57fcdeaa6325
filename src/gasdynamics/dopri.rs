//! One step of the Dormand–Prince 5(4) embedded Runge–Kutta pair (J. R. Dormand and
//! P. J. Prince, *J. Comput. Appl. Math.* 6, 1980; the tableau of Hairer, Nørsett & Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., Table II.5.2), advancing the
//! fifth-order solution and estimating its error by the fourth-order one.

/// The number of integrated variables.
pub(crate) const N: usize = 8;
/// A state or rate vector.
pub(crate) type Vector = [f64; N];

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19_372.0 / 6_561.0,
        -25_360.0 / 2_187.0,
        64_448.0 / 6_561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9_017.0 / 3_168.0,
        -355.0 / 33.0,
        46_732.0 / 5_247.0,
        49.0 / 176.0,
        -5_103.0 / 18_656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1_113.0,
        125.0 / 192.0,
        -2_187.0 / 6_784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights minus fourth-order weights: the error estimate.
const E: [f64; 7] = [
    71.0 / 57_600.0,
    0.0,
    -71.0 / 16_695.0,
    71.0 / 1_920.0,
    -17_253.0 / 339_200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// The result of a step: the new state, its rate (the first stage of the next step), and the
/// error estimate of each variable.
pub(crate) struct Step {
    pub y: Vector,
    pub rate: Vector,
    pub error: Vector,
}

/// A step of size `h` from `(t, y)` with the rate `k1 = f(t, y)` known. `f` returns `None` where
/// the right-hand side is not to be evaluated (beyond a singularity): the step fails.
pub(crate) fn step(
    f: &mut impl FnMut(f64, &Vector) -> Option<Vector>,
    t: f64,
    y: &Vector,
    k1: &Vector,
    h: f64,
) -> Option<Step> {
    let mut k = [[0.0; N]; 7];
    k[0] = *k1;
    let mut y_stage = *y;
    for s in 1..7 {
        for i in 0..N {
            let mut acc = 0.0;
            for (j, kj) in k.iter().enumerate().take(s) {
                acc += A[s][j] * kj[i];
            }
            y_stage[i] = y[i] + h * acc;
        }
        k[s] = f(t + C[s] * h, &y_stage)?;
    }
    // Stage 7 is evaluated at the fifth-order solution itself (first same as last).
    let mut error = [0.0; N];
    for (i, e) in error.iter_mut().enumerate() {
        *e = h * (0..7).map(|s| E[s] * k[s][i]).sum::<f64>();
    }
    Some(Step {
        y: y_stage,
        rate: k[6],
        error,
    })
}
