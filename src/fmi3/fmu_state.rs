//! fmi3Get/Set/FreeFMUState and the serialization functions: the shared instance's
//! [`Instance::save`], [`Instance::restore`], [`Instance::serialize`] and
//! [`Instance::deserialize`], behind the FMI 3.0 signatures. A state pointer the host hands
//! back is checked for the model's tag ([`Core::from_host`]) before it is read, and a
//! serialized state starts with the model's GUID and a checksum, so a state of another FMU is
//! refused by name.
#![allow(clippy::missing_safety_doc)]

use super::export::{bad_args, with};
use super::ffi::*;
use super::state_machine::Call;
use crate::fmi2::export::slice;
use crate::fmi2::instance::{Core, Instance};
use crate::fmi2::Model;

/// fmi3GetFMUState (a state passed back in `*state` is overwritten in place of a new one).
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with::<M>(c, Call::FmuState, |i| {
        if state.is_null() {
            return Err(bad_args("FMUState"));
        }
        if !(*state).is_null() {
            Core::<M>::from_host(*state as *const u8)?;
            i.save_into(&mut *(*state as *mut Core<M>));
            return Ok(fmi3OK);
        }
        *state = Box::into_raw(i.save()) as fmi3FMUState;
        Ok(fmi3OK)
    })
}

/// fmi3SetFMUState.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    with::<M>(c, Call::FmuState, |i| {
        if state.is_null() {
            return Err(bad_args("FMUState"));
        }
        i.restore(Core::<M>::from_host(state as *const u8)?);
        Ok(fmi3OK)
    })
}

/// fmi3FreeFMUState.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with::<M>(c, Call::FmuState, |_| {
        if !state.is_null() && !(*state).is_null() {
            Core::<M>::from_host(*state as *const u8)?;
            drop(Box::from_raw(*state as *mut Core<M>));
            *state = std::ptr::null_mut();
        }
        Ok(fmi3OK)
    })
}

/// fmi3SerializedFMUStateSize.
pub unsafe fn serialized_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with::<M>(c, Call::FmuState, |_| {
        if state.is_null() || size.is_null() {
            return Err(bad_args("FMUState or size"));
        }
        *size = Instance::<M>::serialize(Core::<M>::from_host(state as *const u8)?)?.len();
        Ok(fmi3OK)
    })
}

/// fmi3SerializeFMUState.
pub unsafe fn serialize<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    out: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    with::<M>(c, Call::FmuState, |_| {
        if state.is_null() || out.is_null() {
            return Err(bad_args("FMUState or serializedState"));
        }
        let bytes = Instance::<M>::serialize(Core::<M>::from_host(state as *const u8)?)?;
        if bytes.len() > size {
            return Err((
                fmi3Error,
                format!(
                    "buffer of {size} bytes is smaller than the {} needed",
                    bytes.len()
                ),
            ));
        }
        std::ptr::copy_nonoverlapping(bytes.as_ptr(), out, bytes.len());
        Ok(fmi3OK)
    })
}

/// fmi3DeserializeFMUState.
pub unsafe fn deserialize<M: Model>(
    c: fmi3Instance,
    data: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    with::<M>(c, Call::FmuState, |_| {
        let bytes = slice(data, size).ok_or_else(|| bad_args("serializedState"))?;
        if state.is_null() {
            return Err(bad_args("FMUState"));
        }
        let core = Instance::<M>::deserialize(bytes)?;
        *state = Box::into_raw(Box::new(core)) as fmi3FMUState;
        Ok(fmi3OK)
    })
}
