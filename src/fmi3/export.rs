//! The FMI 3.0 co-simulation functions, generic over [`Model`]: the call-sequence check and
//! panic containment (`with`), instantiation, the life cycle and the values; the step is in
//! `step`. The FMU state is in [`super::fmu_state`], the dependencies in
//! [`super::dependencies`], the functions that are not provided in [`super::refused`].
//!
//! Every function checks its pointers, checks the call sequence against the table in
//! [`super::state_machine`], runs its body inside [`guarded`] (a panic becomes fmi3Fatal) and
//! logs every non-OK status through the host's `logMessage`.
#![allow(clippy::missing_safety_doc)]

mod step;

pub use step::do_step;

use super::ffi::*;
use super::state_machine::{Call, Mode};
pub(crate) use crate::fmi2::export::bad_args;
pub use crate::fmi2::export::free_instance;
use crate::fmi2::export::{c_str, category_names, slice};
use crate::fmi2::guard::guarded;
use crate::fmi2::instance::{Failure, Instance};
use crate::fmi2::logger::Logger;
use crate::fmi2::{Model, State, VarType};

/// Runs `body` on the instance behind `c` with every check and containment in place.
#[inline(always)]
pub(crate) unsafe fn with<M: Model>(
    c: fmi3Instance,
    call: Call,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi3Status, Failure>,
) -> fmi3Status {
    with_args(c, call, || Ok(()), body)
}

/// [`with`], checking the call's own arguments with `args` (which must not panic) after the
/// call sequence and before `body`: a refusal there returns on its own path, so that the
/// body's successful return stays a plain return of its status.
#[inline(always)]
pub(crate) unsafe fn with_args<M: Model>(
    c: fmi3Instance,
    call: Call,
    args: impl FnOnce() -> Result<(), Failure>,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi3Status, Failure>,
) -> fmi3Status {
    if c.is_null() {
        return fmi3Error;
    }
    let inst = c as *mut Instance<M>;
    // One test of the state's bit, as in FMI 2.0 (the mode table folded into a state mask).
    if !call.is_allowed_in_state((*inst).state) {
        return refused(&mut *inst, call.name());
    }
    if let Err(e) = args() {
        return failed(&mut *inst, call.name(), Ok(Err(e)));
    }
    match guarded(|| body(&mut *inst)) {
        Ok(Ok(s)) => s,
        other => failed(&mut *inst, call.name(), other),
    }
}

/// A call made in a mode where it is not allowed (fmi3Fatal included).
#[cold]
#[inline(never)]
fn refused<M: Model>(inst: &mut Instance<M>, call: &str) -> fmi3Status {
    let mode = Mode::of(inst.state);
    if mode == Mode::Fatal {
        let m = format!("{call} called after fmi3Fatal");
        inst.logger.log(fmi3Error, &m);
        return fmi3Error;
    }
    let m = format!(
        "{call} is not allowed in {} (FMI 3.0 co-simulation call sequence)",
        mode.name()
    );
    inst.logger.log(fmi3Error, &m);
    inst.state = State::Error;
    fmi3Error
}

/// A body that failed (a non-OK status with its message) or panicked.
#[cold]
#[inline(never)]
fn failed<M: Model>(
    inst: &mut Instance<M>,
    call: &str,
    outcome: Result<Result<fmi3Status, Failure>, String>,
) -> fmi3Status {
    match outcome {
        Ok(Ok(s)) => s,
        Ok(Err((s, m))) => {
            inst.logger.log(s, &m);
            if s == fmi3Error {
                inst.state = State::Error;
            }
            s
        }
        Err(panic) => {
            let m = format!("internal error in {call}: {panic}");
            inst.logger.log(fmi3Fatal, &m);
            inst.state = State::Fatal;
            fmi3Fatal
        }
    }
}

/// The value reference of the independent variable `time`, which FMI 3.0 requires: the first
/// one after the variable table (value reference = table index for every other variable).
pub fn time_value_reference<M: Model>() -> fmi3ValueReference {
    M::variables().len() as fmi3ValueReference
}

/// fmi3InstantiateCoSimulation.
///
/// The `instantiationToken` must be the model's GUID. `eventModeUsed = true` is refused (the
/// standard allows it only with `hasEventMode="true"`). `earlyReturnAllowed` is accepted and
/// has no effect: fmi3DoStep never returns early. `requiredIntermediateVariables` are ignored
/// and `intermediateUpdate` is never called (`providesIntermediateUpdate="false"`).
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    event_mode_used: fmi3Boolean,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let name = c_str(instance_name).unwrap_or("").to_string();
    let logger = Logger::fmi3(log_message, environment, &name, logging_on != fmi3False);
    let made = guarded(|| {
        if name.trim().is_empty() {
            return Err("fmi3InstantiateCoSimulation: instanceName is NULL or empty".to_string());
        }
        match c_str(instantiation_token) {
            Some(g) if g == M::GUID => {}
            g => {
                return Err(format!(
                    "fmi3InstantiateCoSimulation: instantiationToken mismatch: expected {}, \
                     got {}",
                    M::GUID,
                    g.unwrap_or("NULL")
                ))
            }
        }
        if event_mode_used != fmi3False {
            return Err(format!(
                "fmi3InstantiateCoSimulation: {} has no Event Mode (hasEventMode=\"false\"): \
                 instantiate it with eventModeUsed = false",
                M::MODEL_IDENTIFIER
            ));
        }
        Ok(Box::new(Instance::<M>::new(logger.clone())))
    });
    match made {
        Ok(Ok(inst)) => {
            inst.logger
                .log(fmi3OK, "instantiated (FMI 3.0 Co-Simulation)");
            Box::into_raw(inst) as fmi3Instance
        }
        Ok(Err(m)) => {
            logger.log(fmi3Error, &m);
            std::ptr::null_mut()
        }
        Err(panic) => {
            let m = format!("internal error in fmi3InstantiateCoSimulation: {panic}");
            logger.log(fmi3Fatal, &m);
            std::ptr::null_mut()
        }
    }
}

/// fmi3SetDebugLogging, with the categories of the modelDescription's `<LogCategories>`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with::<M>(c, Call::SetDebugLogging, |i| {
        let names = category_names(categories, n)?;
        i.set_debug_logging(on != fmi3False, &names).map(|_| fmi3OK)
    })
}

/// fmi3EnterInitializationMode: the start time as FMI 2.0's fmi2SetupExperiment takes it.
/// A tolerance, when defined, must be positive and finite (it is not used: the models have
/// no tolerance-controlled solver); a stop time, when defined, must not be before the start.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    with::<M>(c, Call::EnterInitializationMode, |i| {
        if tolerance_defined != fmi3False && !(tolerance > 0.0 && tolerance.is_finite()) {
            return Err((
                fmi3Error,
                format!("fmi3EnterInitializationMode: tolerance {tolerance} is not positive"),
            ));
        }
        let stop_ok = stop_time.is_finite() && stop_time >= start_time;
        if stop_time_defined != fmi3False && !stop_ok {
            return Err((
                fmi3Error,
                format!(
                    "fmi3EnterInitializationMode: stopTime {stop_time} s is not a finite time \
                     at or after startTime {start_time} s"
                ),
            ));
        }
        i.setup_experiment(start_time)?;
        i.enter_initialization().map(|_| fmi3OK)
    })
}

/// fmi3ExitInitializationMode: without Event Mode the instance is now in Step Mode (FMI 3.0,
/// section 4.2: fmi3EnterStepMode is only for leaving Event Mode).
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    with::<M>(c, Call::ExitInitializationMode, |i| {
        i.exit_initialization()?;
        i.logger.log(fmi3OK, "initialized: in Step Mode");
        Ok(fmi3OK)
    })
}

/// fmi3Terminate.
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    with::<M>(c, Call::Terminate, |i| i.terminate().map(|_| fmi3OK))
}

/// fmi3Reset.
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    with::<M>(c, Call::Reset, |i| {
        i.reset();
        Ok(fmi3OK)
    })
}

/// The refusal of an `nValues` that is not the number of scalars asked for.
#[cold]
#[inline(never)]
fn wrong_count(n_values: usize, n: usize) -> Failure {
    (
        fmi3Error,
        format!(
            "nValues = {n_values}, but the {n} value references need {n} values (every \
             variable of this FMU is a scalar)"
        ),
    )
}

/// fmi3GetFloat64 / fmi3GetInt32 / fmi3GetBoolean, by type. The independent variable `time`
/// ([`time_value_reference`]) reads as the instance's time.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub unsafe fn get<M: Model, T>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    out: *mut T,
    n_values: usize,
    ty: VarType,
    convert: impl Fn(f64) -> T,
) -> fmi3Status {
    let args = || {
        slice(vr, n).ok_or_else(|| bad_args("valueReferences"))?;
        if n_values != n {
            return Err(wrong_count(n_values, n));
        }
        if out.is_null() && n > 0 {
            return Err(bad_args("values"));
        }
        Ok(())
    };
    with_args::<M>(c, Call::Get, args, |i| {
        // Checked by `args`.
        let vrs = slice(vr, n).unwrap_or_default();
        // `time` is not in the variable table, so the shared loop reaches it only where it
        // would refuse an unknown value reference: the known ones cost what they do in FMI 2.0.
        i.get_or(
            vrs,
            ty,
            |i, v| (ty == VarType::Real && v == time_value_reference::<M>()).then(|| i.time_s()),
            |k, x| *out.add(k) = convert(x),
        )
        .map(|_| fmi3OK)
    })
}

/// A refused fmi3Set*: when the value references include `time`, that is the reason given
/// (it is outside the variable table, so the shared check refuses it as unknown, before
/// anything is applied).
#[cold]
#[inline(never)]
fn set_refused<M: Model>(vrs: &[fmi3ValueReference], e: Failure) -> Failure {
    let time_vr = time_value_reference::<M>();
    if vrs.contains(&time_vr) {
        return (
            fmi3Error,
            format!(
                "value reference {time_vr} is `time`, the independent variable: it cannot be set"
            ),
        );
    }
    e
}

/// fmi3SetFloat64 / fmi3SetInt32 / fmi3SetBoolean, by type: every value is checked (type,
/// causality, finiteness, range) before any is applied.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub unsafe fn set<M: Model, T: Copy>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    value: *const T,
    n_values: usize,
    ty: VarType,
    convert: impl Fn(T) -> f64,
) -> fmi3Status {
    let args = || {
        slice(vr, n).ok_or_else(|| bad_args("valueReferences"))?;
        if n_values != n {
            return Err(wrong_count(n_values, n));
        }
        slice(value, n).ok_or_else(|| bad_args("values"))?;
        Ok(())
    };
    with_args::<M>(c, Call::Set, args, |i| {
        // Checked by `args`.
        let (vrs, vals) = (
            slice(vr, n).unwrap_or_default(),
            slice(value, n).unwrap_or_default(),
        );
        match i.set(vrs, ty, |k| convert(vals[k])) {
            Ok(()) => Ok(fmi3OK),
            Err(e) => Err(set_refused::<M>(vrs, e)),
        }
    })
}
