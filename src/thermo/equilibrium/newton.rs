//! The Newton iteration of the element-potential method (Gordon & McBride, NASA RP-1311,
//! 1994, chapter 2, eqs. 2.24-2.28, with the step control of section 3.3).
//!
//! Unknowns: the corrections Δln n_j of every species, the Lagrange multipliers π_i of the
//! element balances, Δln n of the total moles and, for (h,p) and (s,p), Δln T. The species
//! corrections are eliminated, which leaves a system of (elements + 2) equations. Amounts are
//! carried as logarithms, so trace species never underflow: a species is kept at no less than
//! `LN_X_FLOOR` (mole fraction 1e-300) below the total.

// The Newton sums index several parallel arrays (species × elements) by the same index.
#![allow(clippy::needless_range_loop)]

use super::super::data::{N_SPECIES, SPECIES};
use super::super::error::ThermoError;
use super::super::species::{N_ELEMENTS, P_REF_PA};
use crate::constants::R_UNIVERSAL_J_MOL_K;
use nalgebra::{SMatrix, SVector};

/// The padded Newton matrix: rows 0..4 elements, 4 total moles, 5 temperature.
pub(crate) type Mat = SMatrix<f64, 6, 6>;
/// A right-hand side of [`Mat`].
pub(crate) type Vec6 = SVector<f64, 6>;
/// Row and column of Δln n.
pub(crate) const ROW_N: usize = N_ELEMENTS;
/// Row and column of Δln T.
pub(crate) const ROW_T: usize = N_ELEMENTS + 1;

/// Lowest ln(n_j/n) a species is given (mole fraction 1e-300, still a normal double).
pub(crate) const LN_X_FLOOR: f64 = -690.8;
/// ln(1e-8): below it a species counts as trace for the step control (RP-1311 eq. 3.2).
const LN_X_TRACE: f64 = -18.420_680_743_952_367;
/// ln(1e-4): a trace species may grow to this in one step (RP-1311 eq. 3.2).
const LN_X_TRACE_STEP: f64 = -9.210_340_371_976_184;
/// Convergence: every x_j |Δln n_j|, |Δln n| and |Δln T| below this. RP-1311 uses 0.5e-5;
/// tighter here so that mole fractions are good to about 1e-10 and element balances to
/// round-off (the quadratic convergence makes the extra iteration cheap).
const TOLERANCE: f64 = 1e-11;
/// Iteration limit; gas-phase problems of this size converge in 5-40.
pub(crate) const MAX_ITERATIONS: usize = 200;
/// Temperature bounds during the iteration, K (the final T is checked against the data).
const T_ITERATION_MIN_K: f64 = 100.0;
const T_ITERATION_MAX_K: f64 = 9000.0;

/// What is held fixed besides the pressure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Constraint {
    /// Temperature, K.
    Tp(f64),
    /// Specific enthalpy, J/kg.
    Hp(f64),
    /// Specific entropy, J/(kg K).
    Sp(f64),
}

impl Constraint {
    pub(crate) fn name(&self) -> &'static str {
        match self {
            Constraint::Tp(_) => "TP",
            Constraint::Hp(_) => "HP",
            Constraint::Sp(_) => "SP",
        }
    }
}

/// Which elements and species take part.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Active {
    pub(crate) elements: [bool; N_ELEMENTS],
    pub(crate) species: [bool; N_SPECIES],
}

impl Active {
    /// Elements with a positive amount and the species made only of them.
    pub(crate) fn of(b0: &[f64; N_ELEMENTS]) -> Active {
        let elements = b0.map(|b| b > 0.0);
        let species = SPECIES.map(|s| s.atoms.iter().zip(&elements).all(|(&a, &on)| a == 0 || on));
        Active { elements, species }
    }
}

/// One iterate: logarithms of species moles (mol/kg) and of the total, and ln T.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Iterate {
    pub(crate) ln_nj: [f64; N_SPECIES],
    pub(crate) ln_n: f64,
    pub(crate) ln_t: f64,
}

impl Iterate {
    /// The cold start of RP-1311 section 3.4: equal moles of every active species, T = 3800 K
    /// unless fixed.
    pub(crate) fn cold(b0: &[f64; N_ELEMENTS], active: &Active, t_k: f64) -> Iterate {
        let count = active.species.iter().filter(|&&a| a).count().max(1) as f64;
        let n0 = 0.5 * b0.iter().sum::<f64>();
        Iterate {
            ln_nj: [(n0 / count).ln(); N_SPECIES],
            ln_n: n0.ln(),
            ln_t: t_k.ln(),
        }
    }
}

#[inline]
fn atoms(j: usize) -> [f64; N_ELEMENTS] {
    SPECIES[j].atoms.map(f64::from)
}

/// Iterates to equilibrium from `it`; returns the number of iterations.
pub(crate) fn iterate(
    b0: &[f64; N_ELEMENTS],
    p_pa: f64,
    constraint: Constraint,
    active: &Active,
    it: &mut Iterate,
) -> Result<usize, ThermoError> {
    let ln_p = (p_pa / P_REF_PA).ln();
    if let Constraint::Tp(t) = constraint {
        it.ln_t = t.ln();
    }
    let mut residual = f64::INFINITY;
    for iteration in 1..=MAX_ITERATIONS {
        let t = it.ln_t.exp();
        let mut nj = [0.0; N_SPECIES];
        let mut mu = [0.0; N_SPECIES];
        let mut h = [0.0; N_SPECIES];
        let mut cp = [0.0; N_SPECIES];
        let mut s = [0.0; N_SPECIES];
        let mut n_sum = 0.0;
        for j in 0..N_SPECIES {
            if !active.species[j] {
                continue;
            }
            let st = SPECIES[j].standard(t);
            nj[j] = it.ln_nj[j].exp();
            n_sum += nj[j];
            let ln_x = it.ln_nj[j] - it.ln_n;
            mu[j] = st.h_rt - st.s_r + ln_x + ln_p;
            h[j] = st.h_rt;
            cp[j] = st.cp_r;
            s[j] = st.s_r - ln_x - ln_p;
        }
        let n = it.ln_n.exp();
        let mut g = Mat::zeros();
        let mut rhs = Vec6::zeros();
        let mut b = [0.0; N_ELEMENTS];
        let (mut sum_nmu, mut sum_nh) = (0.0, 0.0);
        let (mut row_t_n, mut row_t_t, mut rhs_t) = (0.0, 0.0, 0.0);
        let mut row_t_el = [0.0; N_ELEMENTS];
        let energy = !matches!(constraint, Constraint::Tp(_));
        let entropy_row = matches!(constraint, Constraint::Sp(_));
        for j in 0..N_SPECIES {
            if !active.species[j] {
                continue;
            }
            let a = atoms(j);
            let w = if entropy_row { s[j] } else { h[j] };
            for k in 0..N_ELEMENTS {
                if a[k] == 0.0 {
                    continue;
                }
                let akn = a[k] * nj[j];
                b[k] += akn;
                for i in 0..N_ELEMENTS {
                    g[(k, i)] += akn * a[i];
                }
                rhs[k] += akn * mu[j];
                if energy {
                    g[(k, ROW_T)] += akn * h[j];
                    row_t_el[k] += akn * w;
                }
            }
            sum_nmu += nj[j] * mu[j];
            sum_nh += nj[j] * h[j];
            if energy {
                row_t_n += nj[j] * w;
                row_t_t += nj[j] * (cp[j] + h[j] * w);
                rhs_t += nj[j] * w * mu[j];
            }
        }
        for k in 0..N_ELEMENTS {
            if active.elements[k] {
                g[(k, ROW_N)] = b[k];
                g[(ROW_N, k)] = b[k];
                rhs[k] += b0[k] - b[k];
                if energy {
                    g[(ROW_T, k)] = row_t_el[k];
                }
            } else {
                g[(k, k)] = 1.0;
            }
        }
        g[(ROW_N, ROW_N)] = n_sum - n;
        rhs[ROW_N] = n - n_sum + sum_nmu;
        match constraint {
            Constraint::Tp(_) => g[(ROW_T, ROW_T)] = 1.0,
            Constraint::Hp(h0) => {
                g[(ROW_N, ROW_T)] = sum_nh;
                g[(ROW_T, ROW_N)] = row_t_n;
                g[(ROW_T, ROW_T)] = row_t_t;
                rhs[ROW_T] = h0 / (R_UNIVERSAL_J_MOL_K * t) - sum_nh + rhs_t;
            }
            Constraint::Sp(s0) => {
                g[(ROW_N, ROW_T)] = sum_nh;
                g[(ROW_T, ROW_N)] = row_t_n;
                g[(ROW_T, ROW_T)] = row_t_t;
                rhs[ROW_T] = s0 / R_UNIVERSAL_J_MOL_K - row_t_n + n - n_sum + rhs_t;
            }
        }
        let x = g.lu().solve(&rhs).ok_or(ThermoError::Singular {
            problem: constraint.name(),
            iteration,
        })?;
        if x.iter().any(|v| !v.is_finite()) {
            return Err(ThermoError::Singular {
                problem: constraint.name(),
                iteration,
            });
        }
        let dln_n = x[ROW_N];
        let dln_t = if energy { x[ROW_T] } else { 0.0 };
        let mut dln_nj = [0.0; N_SPECIES];
        residual = dln_n.abs().max(dln_t.abs());
        let mut lambda1_den: f64 = 5.0 * dln_t.abs().max(dln_n.abs());
        let mut lambda2: f64 = 1.0;
        for j in 0..N_SPECIES {
            if !active.species[j] {
                continue;
            }
            let a = atoms(j);
            let mut d = -mu[j] + dln_n + h[j] * dln_t;
            for k in 0..N_ELEMENTS {
                d += a[k] * x[k];
            }
            dln_nj[j] = d;
            residual = residual.max(nj[j] / n_sum * d.abs());
            let ln_x = it.ln_nj[j] - it.ln_n;
            if ln_x > LN_X_TRACE {
                if d > 0.0 {
                    lambda1_den = lambda1_den.max(d);
                }
            } else if d >= 0.0 && d - dln_n > 0.0 {
                lambda2 = lambda2.min(((-ln_x + LN_X_TRACE_STEP) / (d - dln_n)).abs());
            }
        }
        let lambda1 = if lambda1_den > 2.0 {
            2.0 / lambda1_den
        } else {
            1.0
        };
        let lambda = lambda1.min(lambda2).min(1.0);
        it.ln_n += lambda * dln_n;
        it.ln_t = (it.ln_t + lambda * dln_t).clamp(T_ITERATION_MIN_K.ln(), T_ITERATION_MAX_K.ln());
        for j in 0..N_SPECIES {
            if active.species[j] {
                it.ln_nj[j] = (it.ln_nj[j] + lambda * dln_nj[j]).max(it.ln_n + LN_X_FLOOR);
            }
        }
        if residual <= TOLERANCE && lambda == 1.0 {
            return Ok(iteration);
        }
    }
    Err(ThermoError::NotConverged {
        problem: constraint.name(),
        iterations: MAX_ITERATIONS,
        residual,
    })
}
