//! fmi3DoStep: its out-arguments, the step itself (the FMI 2.0 layer's [`Instance::do_step_and`])
//! and the out-arguments of a step that was not done.
#![allow(clippy::missing_safety_doc)]

use super::{bad_args, with_args};
use crate::fmi2::instance::{Failure, Instance};
use crate::fmi2::Model;
use crate::fmi3::ffi::*;
use crate::fmi3::state_machine::Call;

/// fmi3DoStep: never returns early and never needs event handling; `terminateSimulation` is
/// the model's [`Model::terminated`], `lastSuccessfulTime` the time it reached.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    let outs = || {
        // Any of the four NULL: the smallest address is 0 (three compares, one branch).
        let least = (event_handling_needed as usize)
            .min(terminate_simulation as usize)
            .min(early_return as usize)
            .min(last_successful_time as usize);
        if least == 0 {
            return Err(null_out_argument(
                event_handling_needed,
                terminate_simulation,
                early_return,
                last_successful_time,
            ));
        }
        // Never set, whatever the step does: written here, these two pointers need not
        // survive the step.
        *event_handling_needed = fmi3False;
        *early_return = fmi3False;
        Ok(())
    };
    with_args::<M>(c, Call::DoStep, outs, |i| {
        let stepped = i.do_step_and(t, h, |i| {
            *terminate_simulation = i.model().terminated() as fmi3Boolean;
            // After a full step the time reached is t + h.
            *last_successful_time = i.time_s();
        });
        match stepped {
            Ok(()) => Ok(fmi3OK),
            Err(e) => Err(step_not_done(
                i,
                e,
                terminate_simulation,
                last_successful_time,
            )),
        }
    })
}

/// The refusal of an fmi3DoStep whose out-arguments include NULL, naming the first.
#[cold]
#[inline(never)]
fn null_out_argument(
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> Failure {
    bad_args(if event_handling_needed.is_null() {
        "eventHandlingNeeded"
    } else if terminate_simulation.is_null() {
        "terminateSimulation"
    } else if early_return.is_null() {
        "earlyReturn"
    } else {
        debug_assert!(last_successful_time.is_null());
        "lastSuccessfulTime"
    })
}

/// The out-arguments of a step that failed or was discarded (or was refused for its
/// arguments): `lastSuccessfulTime` is the model's own answer (FMI 2.0's
/// fmi2LastSuccessfulTime), else the last communication point.
#[cold]
#[inline(never)]
unsafe fn step_not_done<M: Model>(
    i: &Instance<M>,
    e: Failure,
    terminate_simulation: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> Failure {
    *terminate_simulation = i.model().terminated() as fmi3Boolean;
    *last_successful_time = i.model().last_successful_time_s().unwrap_or(i.time_s());
    e
}
