//! Algebraic loops: the inputs that close a loop are iterated to a fixed point with
//! relaxation; when that stalls or diverges, Newton's method with a finite-difference
//! Jacobian takes over. Both are capped; a failure names the loop's variables.

use super::error::{MasterError, Result};
use super::instance::Instance;
use super::ports::Ports;
use super::system::Wiring;
use nalgebra::{DMatrix, DVector};

/// Settings of the loop solver.
#[derive(Clone, Copy, Debug)]
pub struct LoopSettings {
    /// Converged when every `|g(x) - x| <= tolerance * max(1, |x|)`.
    pub tolerance: f64,
    /// Cap on fixed-point iterations before Newton takes over.
    pub max_fixed_point: usize,
    /// Cap on Newton iterations.
    pub max_newton: usize,
    /// Relaxation factor of the fixed-point update (1: none).
    pub relaxation: f64,
}

impl Default for LoopSettings {
    fn default() -> Self {
        Self {
            tolerance: 1e-12,
            max_fixed_point: 100,
            max_newton: 30,
            relaxation: 1.0,
        }
    }
}

/// One loop of a system, solved in place.
pub struct LoopSolve<'a> {
    /// The system.
    pub w: &'a Wiring,
    /// Components in the loop.
    pub comps: &'a [usize],
    /// Links whose inputs are iterated.
    pub links: &'a [usize],
    /// Names for messages.
    pub names: &'a [String],
}

impl LoopSolve<'_> {
    /// Sets the loop inputs to `x`, evaluates the loop's components and returns what the
    /// inputs would be from the new outputs.
    fn eval(
        &self,
        ports: &mut Ports,
        inst: &mut [Instance],
        x: &[f64],
        g: &mut [f64],
    ) -> Result<()> {
        for (k, &l) in self.links.iter().enumerate() {
            ports.values[ports.link_slots[l]] = x[k];
        }
        for &c in self.comps {
            ports.push_inputs(c, &mut inst[c])?;
        }
        for &c in self.comps {
            ports.get_outputs(c, &mut inst[c])?;
        }
        for (k, &l) in self.links.iter().enumerate() {
            g[k] = ports.link_target_value(self.w, l);
        }
        Ok(())
    }

    fn residual(x: &[f64], g: &[f64]) -> f64 {
        x.iter()
            .zip(g)
            .map(|(a, b)| (b - a).abs() / a.abs().max(1.0))
            .fold(0.0, f64::max)
    }

    /// Solves the loop at time `t_s`; returns the number of evaluations.
    pub fn solve(
        &self,
        ports: &mut Ports,
        inst: &mut [Instance],
        s: &LoopSettings,
        t_s: f64,
    ) -> Result<usize> {
        for &c in self.comps {
            ports.set_inputs(c, &mut inst[c])?;
            ports.get_outputs(c, &mut inst[c])?;
        }
        let n = self.links.len();
        let mut x: Vec<f64> = self
            .links
            .iter()
            .map(|&l| ports.link_target_value(self.w, l))
            .collect();
        let mut g = vec![0.0; n];
        let mut evals = 0;
        let mut r_prev = f64::INFINITY;
        let mut growing = 0;
        let mut r = f64::INFINITY;
        for _ in 0..s.max_fixed_point {
            self.eval(ports, inst, &x, &mut g)?;
            evals += 1;
            r = Self::residual(&x, &g);
            if !r.is_finite() {
                break;
            }
            if r <= s.tolerance {
                return self.finish(ports, inst, &g, evals);
            }
            growing = if r > r_prev { growing + 1 } else { 0 };
            if growing >= 3 {
                break;
            }
            r_prev = r;
            for k in 0..n {
                x[k] += s.relaxation * (g[k] - x[k]);
            }
        }
        // Newton on F(x) = g(x) - x.
        let mut gp = vec![0.0; n];
        for _ in 0..s.max_newton {
            self.eval(ports, inst, &x, &mut g)?;
            evals += 1;
            r = Self::residual(&x, &g);
            if r <= s.tolerance {
                return self.finish(ports, inst, &g, evals);
            }
            if !r.is_finite() {
                break;
            }
            let f = DVector::from_iterator(n, (0..n).map(|k| g[k] - x[k]));
            let mut jac = DMatrix::zeros(n, n);
            for j in 0..n {
                let dx = 1e-7 * x[j].abs().max(1.0);
                let mut xp = x.clone();
                xp[j] += dx;
                self.eval(ports, inst, &xp, &mut gp)?;
                evals += 1;
                for i in 0..n {
                    let fp = gp[i] - xp[i];
                    jac[(i, j)] = (fp - f[i]) / dx;
                }
            }
            let Some(step) = jac.lu().solve(&(-f)) else {
                break;
            };
            for k in 0..n {
                x[k] += step[k];
            }
        }
        Err(MasterError::LoopDiverged {
            variables: self.names.join(", "),
            time_s: t_s,
            iterations: evals,
            residual: r,
        })
    }

    /// Leaves the FMUs and the slots at the converged inputs `g`.
    fn finish(
        &self,
        ports: &mut Ports,
        inst: &mut [Instance],
        g: &[f64],
        evals: usize,
    ) -> Result<usize> {
        let mut g2 = vec![0.0; g.len()];
        self.eval(ports, inst, g, &mut g2)?;
        Ok(evals + 1)
    }
}
