//! fmi3Get/Set/FreeFMUState and the serialization functions: the shared instance's
//! [`Instance::save`], [`Instance::restore`], [`Instance::serialize`] and
//! [`Instance::deserialize`], behind the FMI 3.0 signatures. A state pointer the host hands
//! back is checked for the model's tag ([`crate::fmi2::instance::Core::from_host`]) before it is read, and a
//! serialized state starts with the model's GUID and a checksum, so a state of another FMU is
//! refused by name.
#![allow(clippy::missing_safety_doc)]

use super::export::{bad_args, with};
use super::ffi::*;
use super::state_machine::Call;
use crate::fmi2::export::slice;
use crate::fmi2::instance::Instance;
use crate::fmi2::Model;

/// fmi3GetFMUState (a state passed back in `*state` is overwritten in place of a new one).
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with::<M>(c, Call::FmuState, |i| {
        if state.is_null() {
            return Err(bad_args("FMUState"));
        }
        // A state the host passes back is overwritten in place.
        i.save_to_host(&mut *state)?;
        Ok(fmi3OK)
    })
}

/// fmi3SetFMUState.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    with::<M>(c, Call::FmuState, |i| {
        if state.is_null() {
            return Err(bad_args("FMUState"));
        }
        i.restore_from_host(state)?;
        Ok(fmi3OK)
    })
}

/// fmi3FreeFMUState.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with::<M>(c, Call::FmuState, |_| {
        if !state.is_null() {
            Instance::<M>::free_host_state(&mut *state)?;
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
        *size = Instance::<M>::serialize_host_state(state)?.len();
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
        Instance::<M>::serialize_to_host(state, out, size)?;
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
        *state = Instance::<M>::deserialize_for_host(bytes)?;
        Ok(fmi3OK)
    })
}
