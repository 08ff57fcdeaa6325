//! The FMI 2.0 co-simulation functions, generic over [`Model`], and the macro that exports
//! them with their C names from an FMU crate.
//!
//! Every function checks its pointers, checks the call sequence against the table in
//! [`super::state_machine`], runs the body inside [`guarded`] (a panic becomes fmi2Fatal) and
//! logs every non-OK status through the host's logger.
#![allow(clippy::missing_safety_doc, non_snake_case)]

use super::ffi::*;
use super::guard::guarded;
use super::instance::{Failure, Instance};
use super::logger::Logger;
use super::model::Model;
use super::state_machine::{Call, State};
use super::variables::VarType;
use std::ffi::{c_char, CStr};

mod fmu_state;
pub use fmu_state::{
    deserialize, free_fmu_state, get_fmu_state, serialize, serialized_size, set_fmu_state,
};

/// The UTF-8 text behind a C string (None for NULL or invalid UTF-8); shared with `fmi3`.
pub(crate) unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

/// The `n` elements behind `p` (None for NULL with `n > 0`); shared with `fmi3`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

/// Runs `body` on the instance behind `c` with every check and containment in place.
///
/// This is the hot path of every FMI call: the null and call-sequence checks, then the body
/// inside [`guarded`]. Messages are formatted only on the cold paths.
#[inline(always)]
unsafe fn with<M: Model>(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, Failure>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    let inst = c as *mut Instance<M>;
    if !call.is_allowed_in((*inst).state) {
        return refused(&mut *inst, call);
    }
    match guarded(|| body(&mut *inst)) {
        Ok(Ok(s)) => s,
        other => failed(&mut *inst, call, other),
    }
}

/// A call made in a state where it is not allowed (fmi2Fatal included).
#[cold]
#[inline(never)]
fn refused<M: Model>(inst: &mut Instance<M>, call: Call) -> fmi2Status {
    if inst.state == State::Fatal {
        inst.logger.log(
            fmi2Error,
            &format!("{} called after fmi2Fatal", call.name()),
        );
        return fmi2Error;
    }
    let m = inst.refusal(call);
    inst.logger.log(fmi2Error, &m);
    inst.state = State::Error;
    fmi2Error
}

/// A body that failed (a non-OK status with its message) or panicked.
#[cold]
#[inline(never)]
fn failed<M: Model>(
    inst: &mut Instance<M>,
    call: Call,
    outcome: Result<Result<fmi2Status, Failure>, String>,
) -> fmi2Status {
    match outcome {
        Ok(Ok(s)) => s,
        Ok(Err((s, m))) => {
            inst.logger.log(s, &m);
            if s == fmi2Error {
                inst.state = State::Error;
            }
            s
        }
        Err(panic) => {
            inst.logger.log(
                fmi2Fatal,
                &format!("internal error in {}: {panic}", call.name()),
            );
            inst.state = State::Fatal;
            fmi2Fatal
        }
    }
}

/// A NULL argument that the call needs; shared with `fmi3` (fmi2Error and fmi3Error are 3).
pub(crate) fn bad_args(what: &str) -> Failure {
    (fmi2Error, format!("invalid arguments: {what} is NULL"))
}

/// The `n` log category names behind `categories` (a NULL or non-UTF-8 name is ""); shared
/// with `fmi3`.
pub(crate) unsafe fn category_names(
    categories: *const fmi2String,
    n: usize,
) -> Result<Vec<String>, Failure> {
    let cats = slice(categories, n).ok_or_else(|| bad_args("categories"))?;
    Ok(cats
        .iter()
        .map(|&p| c_str(p).unwrap_or("").to_string())
        .collect())
}

/// fmi2Instantiate.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    let callbacks = *functions;
    let name = c_str(instance_name).unwrap_or("").to_string();
    let logger = Logger::new(callbacks, &name, logging_on != fmi2False);
    let made = guarded(|| {
        if name.is_empty() {
            return Err("fmi2Instantiate: instanceName is NULL or empty".to_string());
        }
        if fmu_type != fmi2CoSimulation {
            return Err(format!(
                "fmi2Instantiate: {} supports only fmi2CoSimulation (got fmuType {fmu_type})",
                M::MODEL_IDENTIFIER
            ));
        }
        match c_str(guid) {
            Some(g) if g == M::GUID => {}
            g => {
                return Err(format!(
                    "fmi2Instantiate: GUID mismatch: expected {}, got {}",
                    M::GUID,
                    g.unwrap_or("NULL")
                ))
            }
        }
        Ok(Box::new(Instance::<M>::new(logger.clone())))
    });
    match made {
        Ok(Ok(inst)) => {
            inst.logger.log(fmi2OK, "instantiated");
            Box::into_raw(inst) as fmi2Component
        }
        Ok(Err(m)) => {
            logger.log(fmi2Error, &m);
            std::ptr::null_mut()
        }
        Err(panic) => {
            logger.log(
                fmi2Fatal,
                &format!("internal error in fmi2Instantiate: {panic}"),
            );
            std::ptr::null_mut()
        }
    }
}

/// fmi2FreeInstance (and fmi3FreeInstance: the same instance behind the pointer). Also
/// releases an instance left in the Fatal state.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = guarded(|| drop(Box::from_raw(c as *mut Instance<M>)));
}

/// fmi2SetDebugLogging.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with::<M>(c, Call::SetDebugLogging, |i| {
        let names = category_names(categories, n)?;
        i.set_debug_logging(on != fmi2False, &names).map(|_| fmi2OK)
    })
}

/// fmi2SetupExperiment.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    _stop_time_defined: fmi2Boolean,
    _stop_time: fmi2Real,
) -> fmi2Status {
    with::<M>(c, Call::SetupExperiment, |i| {
        i.setup_experiment(start_time).map(|_| fmi2OK)
    })
}

/// fmi2EnterInitializationMode.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, Call::EnterInitializationMode, |i| {
        i.enter_initialization().map(|_| fmi2OK)
    })
}

/// fmi2ExitInitializationMode.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, Call::ExitInitializationMode, |i| {
        i.exit_initialization()?;
        i.logger.log(fmi2OK, "initialized");
        Ok(fmi2OK)
    })
}

/// fmi2Terminate.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, Call::Terminate, |i| i.terminate().map(|_| fmi2OK))
}

/// fmi2Reset.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, Call::Reset, |i| {
        i.reset();
        Ok(fmi2OK)
    })
}

/// fmi2GetReal / fmi2GetInteger / fmi2GetBoolean, by type.
#[inline(always)]
pub unsafe fn get<M: Model, T>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut T,
    ty: VarType,
    convert: impl Fn(f64) -> T,
) -> fmi2Status {
    with::<M>(c, Call::Get, |i| {
        let vrs = slice(vr, n).ok_or_else(|| bad_args("vr"))?;
        if out.is_null() && n > 0 {
            return Err(bad_args("value"));
        }
        i.get(vrs, ty, |k, x| *out.add(k) = convert(x))
            .map(|_| fmi2OK)
    })
}

/// fmi2SetReal / fmi2SetInteger / fmi2SetBoolean, by type.
#[inline(always)]
pub unsafe fn set<M: Model, T: Copy>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    ty: VarType,
    convert: impl Fn(T) -> f64,
) -> fmi2Status {
    with::<M>(c, Call::Set, |i| {
        let vrs = slice(vr, n).ok_or_else(|| bad_args("vr"))?;
        let vals = slice(value, n).ok_or_else(|| bad_args("value"))?;
        i.set(vrs, ty, |k| convert(vals[k])).map(|_| fmi2OK)
    })
}

/// fmi2GetString / fmi2SetString: these FMUs have no string variables, so any value
/// reference is unknown.
pub unsafe fn strings<M: Model>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    with::<M>(c, call, |_| {
        let vrs = slice(vr, n).ok_or_else(|| bad_args("vr"))?;
        match vrs.first() {
            None => Ok(fmi2OK),
            Some(v) => Err((
                fmi2Error,
                format!(
                    "unknown value reference {v}: {} has no String variables",
                    M::MODEL_IDENTIFIER
                ),
            )),
        }
    })
}

/// fmi2DoStep.
#[inline(always)]
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_prior: fmi2Boolean,
) -> fmi2Status {
    with::<M>(c, Call::DoStep, |i| i.do_step(t, h).map(|_| fmi2OK))
}

/// A function the FMU declares it does not provide (directional and output derivatives,
/// input derivatives).
pub unsafe fn unsupported<M: Model>(c: fmi2Component, call: Call) -> fmi2Status {
    with::<M>(c, call, |_| {
        Err((
            fmi2Error,
            format!(
                "{} is not provided by {} (see its capability flags)",
                call.name(),
                M::MODEL_IDENTIFIER
            ),
        ))
    })
}

/// fmi2CancelStep: steps are synchronous, so there is never one to cancel.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, Call::CancelStep, |_| Ok(fmi2OK))
}

/// fmi2GetStatus / fmi2Get{Real,Integer,Boolean,String}Status.
pub unsafe fn status<M: Model, T>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    out: *mut T,
    pick: fn(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    with::<M>(c, Call::GetStatus, |i| {
        if out.is_null() {
            return Err(bad_args("value"));
        }
        match pick(i, kind) {
            Some(v) => {
                *out = v;
                Ok(fmi2OK)
            }
            None => Err((
                fmi2Discard,
                format!("status kind {kind} is not available for this call"),
            )),
        }
    })
}

/// A text rendered once into `cell` (NULL if rendering panicked), for the `arcc_*` symbols
/// that packaging reads from the built library.
pub fn static_text(
    cell: &'static std::sync::OnceLock<Option<std::ffi::CString>>,
    render: fn() -> String,
) -> *const c_char {
    cell.get_or_init(|| {
        guarded(render)
            .ok()
            .and_then(|t| std::ffi::CString::new(t).ok())
    })
    .as_ref()
    .map_or(std::ptr::null(), |c| c.as_ptr())
}
