//! The FMI 2.0 state functions: get, set and free an FMU state, and serialize it (the
//! instance's half is `instance::fmu_state`).

use super::{bad_args, slice, with};
use crate::fmi2::ffi::*;
use crate::fmi2::instance::{Core, Instance};
use crate::fmi2::model::Model;
use crate::fmi2::state_machine::Call;
use std::ffi::c_char;

/// fmi2GetFMUstate.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with::<M>(c, Call::FmuState, |i| {
        if state.is_null() {
            return Err(bad_args("FMUstate"));
        }
        if !(*state).is_null() {
            // The host passes a previous state back to be overwritten: one of ours only,
            // overwritten in place.
            Core::<M>::from_host(*state as *const u8)?;
            i.save_into(&mut *(*state as *mut Core<M>));
            return Ok(fmi2OK);
        }
        let saved = i.save();
        *state = Box::into_raw(saved) as fmi2FMUstate;
        Ok(fmi2OK)
    })
}

/// fmi2SetFMUstate.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with::<M>(c, Call::FmuState, |i| {
        if state.is_null() {
            return Err(bad_args("FMUstate"));
        }
        i.restore(Core::<M>::from_host(state as *const u8)?);
        Ok(fmi2OK)
    })
}

/// fmi2FreeFMUstate.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with::<M>(c, Call::FmuState, |_| {
        if !state.is_null() && !(*state).is_null() {
            Core::<M>::from_host(*state as *const u8)?;
            drop(Box::from_raw(*state as *mut Core<M>));
            *state = std::ptr::null_mut();
        }
        Ok(fmi2OK)
    })
}

/// fmi2SerializedFMUstateSize.
pub unsafe fn serialized_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with::<M>(c, Call::FmuState, |_| {
        if state.is_null() || size.is_null() {
            return Err(bad_args("FMUstate or size"));
        }
        *size = Instance::<M>::serialize(Core::<M>::from_host(state as *const u8)?)?.len();
        Ok(fmi2OK)
    })
}

/// fmi2SerializeFMUstate.
pub unsafe fn serialize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with::<M>(c, Call::FmuState, |_| {
        if state.is_null() || out.is_null() {
            return Err(bad_args("FMUstate or buffer"));
        }
        let bytes = Instance::<M>::serialize(Core::<M>::from_host(state as *const u8)?)?;
        if bytes.len() > size {
            return Err((
                fmi2Error,
                format!(
                    "buffer of {size} bytes is smaller than the {} needed",
                    bytes.len()
                ),
            ));
        }
        std::ptr::copy_nonoverlapping(bytes.as_ptr() as *const c_char, out, bytes.len());
        Ok(fmi2OK)
    })
}

/// fmi2DeSerializeFMUstate.
pub unsafe fn deserialize<M: Model>(
    c: fmi2Component,
    data: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with::<M>(c, Call::FmuState, |_| {
        let bytes = slice(data as *const u8, size).ok_or_else(|| bad_args("serializedState"))?;
        if state.is_null() {
            return Err(bad_args("FMUstate"));
        }
        let core = Instance::<M>::deserialize(bytes)?;
        *state = Box::into_raw(Box::new(core)) as fmi2FMUstate;
        Ok(fmi2OK)
    })
}
