//! The FMU state of an [`Instance`]: get, set, serialize and deserialize (for rollback).

use super::{err, Core, Failure, Instance};
use crate::fmi2::model::Model;

impl<M: Model> Instance<M> {
    /// fmi2GetFMUstate: a boxed copy of the core.
    pub fn save(&self) -> Box<Core<M>> {
        let mut core = self.core.clone();
        core.state = self.state;
        Box::new(core)
    }

    /// fmi2SetFMUstate.
    pub fn restore(&mut self, core: &Core<M>) {
        self.core = core.clone();
        self.state = core.state;
        self.outputs_dirty = true;
    }

    /// fmi2SerializeFMUstate: the identifier, the GUID and the postcard encoding of the core.
    pub fn serialize(core: &Core<M>) -> Result<Vec<u8>, Failure> {
        let mut bytes = Vec::from(M::GUID.as_bytes());
        postcard::to_io(core, &mut bytes)
            .map_err(|e| err(format!("could not serialize the FMU state: {e}")))?;
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate.
    pub fn deserialize(bytes: &[u8]) -> Result<Core<M>, Failure> {
        let guid = M::GUID.as_bytes();
        if bytes.len() < guid.len() || &bytes[..guid.len()] != guid {
            return Err(err(format!(
                "the serialized state does not belong to {} (GUID {})",
                M::MODEL_IDENTIFIER,
                M::GUID
            )));
        }
        let core: Core<M> = postcard::from_bytes(&bytes[guid.len()..])
            .map_err(|e| err(format!("the serialized FMU state is corrupt: {e}")))?;
        if core.values.len() != M::variables().len() {
            return Err(err(
                "the serialized FMU state has the wrong number of variables",
            ));
        }
        Ok(core)
    }
}
