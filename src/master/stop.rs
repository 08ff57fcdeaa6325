//! Stop conditions besides the stop time: a Boolean output becoming true
//! (`guidance.mission_complete`) or a threshold on any variable
//! (`vehicle_dynamics.altitude_m < 0`).

use super::error::{MasterError, Result};
use super::system::{VarRef, Wiring};

/// A comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

/// A parsed stop condition.
#[derive(Clone, Debug)]
pub struct StopCondition {
    /// The text as given.
    pub text: String,
    /// The variable watched.
    pub var: VarRef,
    /// `None`: stop when the value is non-zero (true).
    pub threshold: Option<(Op, f64)>,
}

impl StopCondition {
    /// Parses `comp.var` or `comp.var OP number` against `w`.
    pub fn parse(w: &Wiring, text: &str) -> Result<Self> {
        let t = text.trim();
        let ops = [("<=", Op::Le), (">=", Op::Ge), ("<", Op::Lt), (">", Op::Gt)];
        let found = ops
            .iter()
            .find_map(|(s, op)| t.find(s).map(|i| (i, s.len(), *op)));
        let (name, threshold) = match found {
            None => (t, None),
            Some((i, len, op)) => {
                let num = t[i + len..].trim();
                let x: f64 = num.parse().map_err(|_| {
                    MasterError::Setting(format!(
                        "stop condition `{text}`: `{num}` is not a number"
                    ))
                })?;
                (t[..i].trim(), Some((op, x)))
            }
        };
        let var = w.lookup(name).ok_or_else(|| {
            MasterError::Setting(format!(
                "stop condition `{text}`: no variable `{name}` in the system"
            ))
        })?;
        Ok(Self {
            text: t.to_string(),
            var,
            threshold,
        })
    }

    /// True when the condition holds for `value`.
    pub fn holds(&self, value: f64) -> bool {
        match self.threshold {
            None => value != 0.0,
            Some((Op::Lt, x)) => value < x,
            Some((Op::Le, x)) => value <= x,
            Some((Op::Gt, x)) => value > x,
            Some((Op::Ge, x)) => value >= x,
        }
    }
}
