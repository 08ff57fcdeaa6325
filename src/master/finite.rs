//! The check that the outputs an FMU returned with fmi2OK are finite: a NaN or an infinity
//! is a warning naming the FMU and the variable (once per variable), or with `--strict` an
//! error that ends the run.

use super::description::{Causality, VarKind};
use super::error::{MasterError, Result};
use super::ports::Ports;
use super::system::{VarRef, Wiring};

/// The Real outputs the master reads, and which were already reported.
pub struct FiniteCheck {
    outputs: Vec<(usize, VarRef)>,
    warned: Vec<bool>,
    strict: bool,
}

impl FiniteCheck {
    /// Watches every Real output in `ports`; `strict` makes a non-finite value an error.
    pub fn new(w: &Wiring, ports: &Ports, strict: bool) -> Self {
        let mut outputs: Vec<(usize, VarRef)> = ports
            .slot_of
            .iter()
            .filter(|(r, _)| {
                let v = w.variable(**r);
                v.causality == Causality::Output && v.kind == VarKind::Real
            })
            .map(|(r, &s)| (s, *r))
            .collect();
        outputs.sort();
        Self {
            warned: vec![false; outputs.len()],
            outputs,
            strict,
        }
    }

    /// Checks the values read at time `t_s`.
    #[inline]
    pub fn check(&mut self, w: &Wiring, values: &[f64], t_s: f64) -> Result<()> {
        if self.outputs.iter().all(|&(s, _)| values[s].is_finite()) {
            return Ok(());
        }
        for (k, &(s, r)) in self.outputs.iter().enumerate() {
            let v = values[s];
            if v.is_finite() || self.warned[k] {
                continue;
            }
            let component = w.components[r.comp].name.clone();
            let variable = w.variable(r).name.clone();
            if self.strict {
                return Err(MasterError::NonFinite {
                    component,
                    variable,
                    time_s: t_s,
                    value: v,
                });
            }
            self.warned[k] = true;
            eprintln!(
                "warning: {component}: output {variable} is {v} at t = {t_s} s, returned \
                 with fmi2OK (reported once; --strict makes it an error)"
            );
        }
        Ok(())
    }
}
