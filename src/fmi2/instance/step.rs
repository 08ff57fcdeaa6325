//! fmi2DoStep (and fmi3DoStep's body) on an [`Instance`]: the step's argument checks, the
//! model's step, and the failures it reports.

use super::{err, Failure, Instance};
use crate::fmi2::ffi::*;
use crate::fmi2::logger::Logger;
use crate::fmi2::model::{Model, ModelError};
use crate::fmi2::state_machine::State;

impl<M: Model> Instance<M> {
    /// fmi2DoStep.
    #[inline(always)]
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), Failure> {
        self.do_step_and(t, h, |_| ())
    }

    /// [`Self::do_step`], calling `done(self)` after a full step, where the time reached is
    /// at hand (fmi3DoStep's out-arguments are written there).
    #[inline(always)]
    pub fn do_step_and(&mut self, t: f64, h: f64, done: impl FnOnce(&Self)) -> Result<(), Failure> {
        // Comparisons rather than is_finite(): NaN fails them all, and they compile to a few
        // instructions on this path that every step takes.
        if !(h > 0.0 && h <= M::MAX_COMMUNICATION_STEP_S && t.abs() < f64::INFINITY) {
            return Err(Self::bad_step(&self.logger, t, h));
        }
        let c = &mut self.core;
        let tol = 1e-9 * c.time_s.abs().max(1.0);
        if (t - c.time_s).abs() > tol {
            Self::time_jump(&self.logger, t, c.time_s);
        }
        let r = c.model.do_step(&c.values, t, h);
        Self::forward_log(&mut c.model, &self.logger);
        match r {
            Ok(()) => {
                // t + h from the master's own communication point: never accumulated here.
                c.time_s = t + h;
                self.outputs_dirty = true;
                done(self);
                Ok(())
            }
            Err(e) => {
                // The core may have advanced part of the step (an FMU that ends the
                // simulation stops at its fmi2LastSuccessfulTime): outputs read now are
                // computed from its state as it is.
                self.outputs_dirty = true;
                Err(self.step_failed(e, t, h))
            }
        }
    }

    #[cold]
    #[inline(never)]
    fn bad_step(logger: &Logger, t: f64, h: f64) -> Failure {
        err(format!(
            "{}DoStep needs a finite time and a positive step of at most {:?} s (the largest \
             communication step of {}), got t = {t:?} s, h = {h:?} s",
            logger.abi_prefix(),
            M::MAX_COMMUNICATION_STEP_S,
            M::MODEL_IDENTIFIER
        ))
    }

    #[cold]
    #[inline(never)]
    fn time_jump(logger: &Logger, t: f64, last_s: f64) {
        logger.log(
            fmi2Warning,
            &format!(
                "{}DoStep at t = {t} s, but the last communication point was {last_s} s; \
                 continuing from the given time",
                logger.abi_prefix()
            ),
        );
    }

    #[cold]
    #[inline(never)]
    fn step_failed(&mut self, e: ModelError, t: f64, h: f64) -> Failure {
        match e {
            ModelError::Discard(m) => {
                self.state = State::StepFailed;
                (
                    fmi2Discard,
                    format!("step from t = {t} s over h = {h} s discarded: {m}"),
                )
            }
            ModelError::Error(m) => err(format!("step at t = {t} s failed: {m}")),
        }
    }
}
