//! One FMU instance: the model, its values, its call-sequence state and its logger. Saving,
//! restoring and serializing its state are in `fmu_state`, the step in `step`.

mod fmu_state;
mod step;

use super::ffi::*;
use super::logger::{Logger, LOG_CATEGORIES};
use super::model::{LogLevel, LogMessage, Model, ModelError};
use super::state_machine::{Call, State};
use super::variables::{SetPhase, Values, VarType, Variable};
use serde::{Deserialize, Serialize};

/// An instance of model `M` behind an `fmi2Component`, or behind an `fmi3Instance` (the FMI 3.0
/// layer in [`crate::fmi3`] maps its calls onto the same methods).
pub struct Instance<M: Model> {
    /// Logging to the host.
    pub logger: Logger,
    /// Call-sequence state.
    pub state: State,
    core: Core<M>,
    outputs_dirty: bool,
}

/// Everything that a saved FMU state holds. `#[repr(C)]` puts `Core::tag` first, so that
/// a state pointer handed back by the host can be recognised before it is used as one
/// (see `fmu_state`).
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
#[repr(C)]
pub struct Core<M: Model> {
    /// [`fmu_state::state_tag`] of `M`: which FMU type the state belongs to.
    tag: u64,
    model: M,
    values: Values,
    start_time_s: f64,
    time_s: f64,
    state: State,
}

/// `x` for a message: plain digits for everyday magnitudes, `1e300` rather than 301 digits.
fn number(x: f64) -> String {
    if x != 0.0 && !(1e-4..1e15).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

/// What a failed check inside an instance returns: the status and the message to log.
pub type Failure = (fmi2Status, String);

fn err(msg: impl Into<String>) -> Failure {
    (fmi2Error, msg.into())
}

impl<M: Model> Instance<M> {
    /// A freshly instantiated model.
    pub fn new(logger: Logger) -> Self {
        Self {
            logger,
            state: State::Instantiated,
            core: Core {
                tag: fmu_state::state_tag::<M>(),
                model: M::new(),
                values: Values::from_table(M::variables()),
                start_time_s: 0.0,
                time_s: 0.0,
                state: State::Instantiated,
            },
            outputs_dirty: true,
        }
    }

    /// Why `call` is not allowed in the current state (the export layer checks
    /// [`Call::is_allowed_in`] on every call and asks this only when it is not).
    pub fn refusal(&self, call: Call) -> String {
        format!(
            "{} is not allowed in state {:?} (FMI 2.0 call sequence)",
            call.name(),
            self.state
        )
    }

    /// The time of the last successful communication point.
    pub fn time_s(&self) -> f64 {
        self.core.time_s
    }

    /// The model (for status queries).
    pub fn model(&self) -> &M {
        &self.core.model
    }

    /// Read-only access to the values (for tests and tools).
    pub fn values(&self) -> &Values {
        &self.core.values
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), Failure> {
        self.logger.logging_on = on;
        if categories.is_empty() {
            self.logger.enabled = [on; LOG_CATEGORIES.len()];
        }
        for cat in categories {
            let Some(i) = LOG_CATEGORIES.iter().position(|(c, _)| c == cat) else {
                return Err(err(format!("unknown log category `{cat}`")));
            };
            if LOG_CATEGORIES[i].0 == "logAll" {
                self.logger.enabled = [on; LOG_CATEGORIES.len()];
            } else {
                self.logger.enabled[i] = on;
            }
        }
        Ok(())
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_time_s: f64) -> Result<(), Failure> {
        if !start_time_s.is_finite() {
            return Err(err(format!("start time {start_time_s} is not finite")));
        }
        self.core.start_time_s = start_time_s;
        self.core.time_s = start_time_s;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> Result<(), Failure> {
        self.state = State::InitializationMode;
        self.outputs_dirty = true;
        Ok(())
    }

    fn model_failure(e: ModelError) -> Failure {
        match e {
            ModelError::Discard(m) => (fmi2Discard, m),
            ModelError::Error(m) => (fmi2Error, m),
        }
    }

    #[inline(always)]
    fn refresh(&mut self) -> Result<(), Failure> {
        let c = &mut self.core;
        if self.state == State::InitializationMode {
            let r = c.model.initialize(&c.values, c.start_time_s);
            Self::forward_log(&mut c.model, &self.logger);
            r.map_err(Self::model_failure)?;
        }
        let r = c.model.update_outputs(&mut c.values);
        Self::forward_log(&mut c.model, &self.logger);
        r.map_err(Self::model_failure)?;
        self.outputs_dirty = false;
        Ok(())
    }

    /// Refuses the first value that is not finite. Inputs and parameters were checked when
    /// set, and integers and booleans are finite by construction, so it is an output.
    fn check_all_finite(&self) -> Result<(), Failure> {
        let values = self.core.values.as_slice();
        match values.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(Self::non_finite_output(i, values[i])),
            None => Ok(()),
        }
    }

    /// The refusal of a value that is not finite, naming its variable.
    #[cold]
    #[inline(never)]
    fn non_finite_output(i: usize, x: f64) -> Failure {
        let name = M::variables().get(i).map_or("?", |v| v.name);
        err(format!(
            "{} computed `{name}` = {x}, not a finite number: refused at the FMU boundary",
            M::MODEL_IDENTIFIER
        ))
    }

    /// Sends the model's pending messages to the host.
    #[inline(always)]
    fn forward_log(model: &mut M, logger: &Logger) {
        let messages = model.take_log();
        if !messages.is_empty() {
            Self::send_log(logger, messages);
        }
    }

    #[cold]
    #[inline(never)]
    fn send_log(logger: &Logger, messages: Vec<LogMessage>) {
        for m in messages {
            let status = match m.level {
                LogLevel::Event => fmi2OK,
                LogLevel::Warning => fmi2Warning,
            };
            logger.log(status, &m.text);
        }
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization(&mut self) -> Result<(), Failure> {
        self.refresh()?;
        self.check_all_finite()?;
        self.state = State::StepComplete;
        Ok(())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<(), Failure> {
        self.state = State::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to the instantiated state with start values.
    pub fn reset(&mut self) {
        self.core = Core {
            tag: fmu_state::state_tag::<M>(),
            model: M::new(),
            values: Values::from_table(M::variables()),
            start_time_s: 0.0,
            time_s: 0.0,
            state: State::Instantiated,
        };
        self.state = State::Instantiated;
        self.outputs_dirty = true;
    }

    #[inline(always)]
    fn lookup(&self, vr: fmi2ValueReference, ty: VarType) -> Result<usize, Failure> {
        let i = vr as usize;
        match M::variables().get(i) {
            Some(v) if v.var_type == ty => Ok(i),
            _ => Err(Self::bad_reference(vr, ty)),
        }
    }

    /// Why `vr` is not a variable of type `ty`.
    #[cold]
    #[inline(never)]
    fn bad_reference(vr: fmi2ValueReference, ty: VarType) -> Failure {
        let table = M::variables();
        match table.get(vr as usize) {
            None => err(format!(
                "unknown value reference {vr} ({} has {} variables)",
                M::MODEL_IDENTIFIER,
                table.len()
            )),
            Some(v) => err(format!(
                "value reference {vr} (`{}`) is a {:?}, not a {ty:?}",
                v.name, v.var_type
            )),
        }
    }

    /// Which variables fmi2Set* may change now.
    #[inline(always)]
    fn set_phase(&self) -> SetPhase {
        match self.state {
            State::Instantiated => SetPhase::Instantiated,
            State::InitializationMode => SetPhase::Initialization,
            _ => SetPhase::Stepping,
        }
    }

    /// fmi2Get{Real,Integer,Boolean}: `out[k]` receives the value of `vrs[k]` as f64.
    #[inline(always)]
    pub fn get(
        &mut self,
        vrs: &[fmi2ValueReference],
        ty: VarType,
        out: impl FnMut(usize, f64),
    ) -> Result<(), Failure> {
        self.get_or(vrs, ty, |_, _| None, out)
    }

    /// [`Self::get`], with `extra(self, vr)` answering a value reference that is not a
    /// variable of type `ty` in the table (FMI 3.0's `time`): asked only on that path, which
    /// is otherwise the refusal, so the loop over known variables is the same as FMI 2.0's.
    #[inline(always)]
    pub fn get_or(
        &mut self,
        vrs: &[fmi2ValueReference],
        ty: VarType,
        extra: impl Fn(&Self, fmi2ValueReference) -> Option<f64>,
        mut out: impl FnMut(usize, f64),
    ) -> Result<(), Failure> {
        if self.outputs_dirty && self.state != State::Error {
            self.refresh()?;
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let i = vr as usize;
            let x = match M::variables().get(i) {
                Some(v) if v.var_type == ty => {
                    let x = self.core.values.real(i);
                    // A non-finite output never leaves the FMU: every value a host reads is
                    // checked here (one comparison each), and all of them once at the end of
                    // initialization.
                    if !x.is_finite() {
                        return Err(Self::non_finite_output(i, x));
                    }
                    x
                }
                _ => match extra(self, vr) {
                    Some(x) => x,
                    None => return Err(Self::bad_reference(vr, ty)),
                },
            };
            out(k, x);
        }
        Ok(())
    }

    /// fmi2Set{Real,Integer,Boolean}: checks every value first, then applies them all.
    #[inline(always)]
    pub fn set(
        &mut self,
        vrs: &[fmi2ValueReference],
        ty: VarType,
        value: impl Fn(usize) -> f64,
    ) -> Result<(), Failure> {
        let phase = self.set_phase();
        let table = M::variables();
        for (k, &vr) in vrs.iter().enumerate() {
            let i = self.lookup(vr, ty)?;
            let var = &table[i];
            let x = value(k);
            let in_range = var.min.map_or(true, |m| x >= m) && var.max.map_or(true, |m| x <= m);
            if !(var.settable(phase) && x.is_finite() && in_range) {
                return Err(self.bad_value(var, x));
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            self.core.values.set_real(vr as usize, value(k));
        }
        self.outputs_dirty = true;
        Ok(())
    }

    /// Why `x` cannot be given to `var` now.
    #[cold]
    #[inline(never)]
    fn bad_value(&self, var: &Variable, x: f64) -> Failure {
        let phase = self.set_phase();
        if !var.settable(phase) {
            return err(format!(
                "`{}` ({:?}, {:?}) cannot be set in state {:?}",
                var.name, var.causality, var.variability, self.state
            ));
        }
        if !x.is_finite() {
            return err(format!(
                "`{}` was set to {x}, not a finite number",
                var.name
            ));
        }
        err(format!(
            "`{}` = {} is outside its range [{}, {}] {}",
            var.name,
            number(x),
            var.min.map_or("-inf".into(), number),
            var.max.map_or("inf".into(), number),
            var.unit
        ))
    }
}
