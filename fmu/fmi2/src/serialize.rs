//! The byte format of a serialized FMU state:
//! `MOBMAN-FMUSTATE\0` (16 bytes), format version (u32 LE), model identifier length (u32 LE)
//! and bytes, then the `bincode` encoding of the instance core (time, values, model state).

use crate::instance::Core;
use crate::model::Model;

const MAGIC: &[u8; 16] = b"MOBMAN-FMUSTATE\0";
/// Bumped whenever the layout of `Core` or of a model's state changes.
pub const FORMAT_VERSION: u32 = 1;

pub fn to_bytes<M: Model>(core: &Core<M>) -> Result<Vec<u8>, String> {
    let id = M::info().model_identifier.as_bytes();
    let mut out = Vec::with_capacity(256);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(id.len() as u32).to_le_bytes());
    out.extend_from_slice(id);
    bincode::serialize_into(&mut out, core)
        .map_err(|e| format!("cannot serialize the state: {e}"))?;
    Ok(out)
}

pub fn from_bytes<M: Model>(data: &[u8]) -> Result<Core<M>, String> {
    let bad = |why: &str| {
        Err(format!(
            "not a serialized state of {}: {why}",
            M::info().model_identifier
        ))
    };
    if data.len() < 24 || &data[..16] != MAGIC {
        return bad("no header");
    }
    let version = u32::from_le_bytes(data[16..20].try_into().unwrap_or_default());
    if version != FORMAT_VERSION {
        return bad(&format!(
            "format version {version}, this FMU reads {FORMAT_VERSION}"
        ));
    }
    let n = u32::from_le_bytes(data[20..24].try_into().unwrap_or_default()) as usize;
    let id = M::info().model_identifier.as_bytes();
    if data.len() < 24 + n || &data[24..24 + n] != id {
        return bad("made by another FMU");
    }
    bincode::deserialize(&data[24 + n..]).map_err(|e| format!("corrupt serialized state: {e}"))
}
