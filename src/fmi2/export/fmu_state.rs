//! The FMI 2.0 state functions: get, set and free an FMU state, and serialize it (the
//! instance's half is `instance::fmu_state`).

use super::{bad_args, slice, with};
use crate::fmi2::ffi::*;
use crate::fmi2::instance::Instance;
use crate::fmi2::model::Model;
use crate::fmi2::state_machine::Call;

/// fmi2GetFMUstate.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with::<M>(c, Call::FmuState, |i| {
        if state.is_null() {
            return Err(bad_args("FMUstate"));
        }
        // A state the host passes back is overwritten in place.
        i.save_to_host(&mut *state)?;
        Ok(fmi2OK)
    })
}

/// fmi2SetFMUstate.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with::<M>(c, Call::FmuState, |i| {
        if state.is_null() {
            return Err(bad_args("FMUstate"));
        }
        i.restore_from_host(state)?;
        Ok(fmi2OK)
    })
}

/// fmi2FreeFMUstate.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with::<M>(c, Call::FmuState, |_| {
        if !state.is_null() {
            Instance::<M>::free_host_state(&mut *state)?;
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
        *size = Instance::<M>::serialize_host_state(state)?.len();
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
        Instance::<M>::serialize_to_host(state, out as *mut u8, size)?;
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
        *state = Instance::<M>::deserialize_for_host(bytes)?;
        Ok(fmi2OK)
    })
}
