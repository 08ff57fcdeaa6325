//! The FMU state of an [`Instance`]: get, set, serialize and deserialize (for rollback).
//!
//! A state handed out by `fmi2GetFMUstate` is a boxed [`Core`] whose first word is a tag
//! derived from the model's GUID ([`state_tag`]). A state pointer the host hands back is
//! checked for that tag ([`Core::from_host`]) before it is read as a `Core<M>`, so a state
//! of another FMU type, or of another model of ours, is refused with fmi2Error instead of
//! being read as this model's (which aborted the host before).
//!
//! A serialized state is the GUID, a CRC-32 of the payload, and the payload (the postcard
//! encoding of the core). Deserialization checks all three, so a state of another FMU or
//! a byte-mutated one is refused rather than restored into NaN outputs.

use super::{err, Core, Failure, Instance};
use crate::fmi2::model::Model;
use std::ffi::c_void;

/// The tag of model `M`'s saved states: FNV-1a (64 bit) of the GUID, computed at compile
/// time. Two models of ours differ in GUID, so in tag.
pub const fn state_tag<M: Model>() -> u64 {
    let bytes = M::GUID.as_bytes();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

impl<M: Model> Core<M> {
    /// The core behind a state pointer from the host, once its tag says it is one of `M`'s.
    ///
    /// # Safety
    /// `state` must be non-null and point to at least 8 readable bytes: a state this FMU
    /// handed out, or a state of another FMU (whose first word then differs).
    pub unsafe fn from_host<'a>(state: *const u8) -> Result<&'a Core<M>, Failure> {
        let tag = std::ptr::read_unaligned(state as *const u64);
        if tag != state_tag::<M>() {
            return Err(err(format!(
                "the FMU state was not made by {} (GUID {}): refused",
                M::MODEL_IDENTIFIER,
                M::GUID
            )));
        }
        Ok(&*(state as *const Core<M>))
    }
}

impl<M: Model> Instance<M> {
    /// fmi2GetFMUstate: a boxed copy of the core.
    pub fn save(&self) -> Box<Core<M>> {
        let mut core = self.core.clone();
        core.state = self.state;
        Box::new(core)
    }

    /// fmi2GetFMUstate into a state the host passes back: overwritten in place, so that a
    /// host saving before every step (the master's rollback) does not reallocate the box.
    pub fn save_into(&self, saved: &mut Core<M>) {
        saved.clone_from(&self.core);
        saved.state = self.state;
    }

    /// fmi2SetFMUstate.
    pub fn restore(&mut self, core: &Core<M>) {
        self.core = core.clone();
        self.state = core.state;
        self.outputs_dirty = true;
    }

    /// fmi2SerializeFMUstate: the GUID, the CRC-32 of the payload (little-endian) and the
    /// payload, the postcard encoding of the core.
    pub fn serialize(core: &Core<M>) -> Result<Vec<u8>, Failure> {
        let payload = postcard::to_stdvec(core)
            .map_err(|e| err(format!("could not serialize the FMU state: {e}")))?;
        let guid = M::GUID.as_bytes();
        let mut bytes = Vec::with_capacity(guid.len() + 4 + payload.len());
        bytes.extend_from_slice(guid);
        bytes.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
        bytes.extend_from_slice(&payload);
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate: refuses a state of another FMU, a damaged one (checksum)
    /// and one whose variable count or tag is not this model's.
    pub fn deserialize(bytes: &[u8]) -> Result<Core<M>, Failure> {
        let guid = M::GUID.as_bytes();
        let Some(rest) = bytes.strip_prefix(guid) else {
            return Err(err(format!(
                "the serialized state does not belong to {} (GUID {})",
                M::MODEL_IDENTIFIER,
                M::GUID
            )));
        };
        let Some((crc, payload)) = rest.split_first_chunk::<4>() else {
            return Err(err("the serialized FMU state is truncated"));
        };
        if u32::from_le_bytes(*crc) != crc32fast::hash(payload) {
            return Err(err(
                "the serialized FMU state is damaged (its CRC-32 does not match): refused",
            ));
        }
        let core: Core<M> = postcard::from_bytes(payload)
            .map_err(|e| err(format!("the serialized FMU state is corrupt: {e}")))?;
        if core.tag != state_tag::<M>() || core.values.len() != M::variables().len() {
            return Err(err(
                "the serialized FMU state does not match this model's variables",
            ));
        }
        Ok(core)
    }
}

/// The states behind the host's pointers: the bodies of the FMI 2.0 and FMI 3.0 state
/// functions (`fmi2::export::fmu_state`, `fmi3::fmu_state`), which keep their own null checks
/// and argument names. A pointer the host passes back is one of ours or refused
/// ([`Core::from_host`]).
impl<M: Model> Instance<M> {
    /// fmi2GetFMUstate / fmi3GetFMUState: into `*slot`, a state of ours the host passes back
    /// overwritten in place ([`Self::save_into`]), else a new one.
    ///
    /// # Safety
    /// `*slot` is null or a state pointer from the host ([`Core::from_host`]).
    pub unsafe fn save_to_host(&self, slot: &mut *mut c_void) -> Result<(), Failure> {
        if slot.is_null() {
            *slot = Box::into_raw(self.save()) as *mut c_void;
        } else {
            Core::<M>::from_host(*slot as *const u8)?;
            self.save_into(&mut *(*slot as *mut Core<M>));
        }
        Ok(())
    }

    /// fmi2SetFMUstate / fmi3SetFMUState.
    ///
    /// # Safety
    /// `state` is a non-null state pointer from the host.
    pub unsafe fn restore_from_host(&mut self, state: *const c_void) -> Result<(), Failure> {
        self.restore(Core::<M>::from_host(state as *const u8)?);
        Ok(())
    }

    /// fmi2FreeFMUstate / fmi3FreeFMUState: frees the state in `*slot` (none if it is null)
    /// and empties the slot.
    ///
    /// # Safety
    /// `*slot` is null or a state pointer from the host.
    pub unsafe fn free_host_state(slot: &mut *mut c_void) -> Result<(), Failure> {
        if !slot.is_null() {
            Core::<M>::from_host(*slot as *const u8)?;
            drop(Box::from_raw(*slot as *mut Core<M>));
            *slot = std::ptr::null_mut();
        }
        Ok(())
    }

    /// The serialized form of the host's state ([`Self::serialize`]).
    ///
    /// # Safety
    /// `state` is a non-null state pointer from the host.
    pub unsafe fn serialize_host_state(state: *const c_void) -> Result<Vec<u8>, Failure> {
        Self::serialize(Core::<M>::from_host(state as *const u8)?)
    }

    /// The host's state serialized into its buffer `out` of `size` bytes.
    ///
    /// # Safety
    /// `state` is a non-null state pointer from the host, `out` points to `size` writable bytes.
    pub unsafe fn serialize_to_host(
        state: *const c_void,
        out: *mut u8,
        size: usize,
    ) -> Result<(), Failure> {
        let bytes = Self::serialize_host_state(state)?;
        if bytes.len() > size {
            return Err(err(format!(
                "buffer of {size} bytes is smaller than the {} needed",
                bytes.len()
            )));
        }
        std::ptr::copy_nonoverlapping(bytes.as_ptr(), out, bytes.len());
        Ok(())
    }

    /// fmi2DeSerializeFMUstate / fmi3DeserializeFMUState: a new state for the host.
    pub fn deserialize_for_host(bytes: &[u8]) -> Result<*mut c_void, Failure> {
        Ok(Box::into_raw(Box::new(Self::deserialize(bytes)?)) as *mut c_void)
    }
}
