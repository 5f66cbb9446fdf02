//! The byte format of a serialized FMU state (spec §4), checked before anything is believed:
//!
//! | bytes | content |
//! |---|---|
//! | 16 | magic `MOBMAN-FMUSTATE\0` |
//! | 4 | format version, u32 little-endian ([`FORMAT_VERSION`]) |
//! | 8 | total length in bytes, this header and the checksum included, u64 LE |
//! | 2 + n | model identifier: length (u16 LE) and UTF-8 bytes |
//! | 2 + n | interface token (the edition's `guid` / `instantiationToken`): length and bytes |
//! | ... | the instance core (time, state-machine state, values, model state) in `postcard` |
//! | 4 | CRC-32 (IEEE) of every byte before it, u32 LE |
//!
//! Any mismatch (magic, version, length, checksum, FMU, interface, payload) is refused with
//! a [`StateError`] naming it; a state is never taken on trust.

use crate::error::{Error, Kind};
use crate::instance::Core;
use crate::model::Model;

const MAGIC: &[u8; 16] = b"MOBMAN-FMUSTATE\0";
/// Bumped whenever the layout of the header, of `Core` or of a model's state changes.
/// 1: bincode payload, no length, GUID or checksum. 2: this format.
pub const FORMAT_VERSION: u32 = 2;
/// Magic, version and length: what must be there before anything else can be read.
const FIXED: usize = 16 + 4 + 8;
const CRC: usize = 4;

/// Why bytes are not a state of this FMU.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StateError {
    #[error("no header (not a serialized FMU state of mobman)")]
    NoHeader,
    #[error("format version {found}, this FMU reads version {FORMAT_VERSION}")]
    Version { found: u32 },
    #[error("{actual} bytes given, the header says {declared} (truncated or padded)")]
    Length { declared: u64, actual: usize },
    #[error("checksum mismatch: the bytes were altered")]
    Checksum,
    #[error("made by the FMU \"{found}\"")]
    OtherFmu { found: String },
    #[error("made by another version or edition of this FMU's interface (token {found})")]
    OtherInterface { found: String },
    #[error("the payload does not decode: {0}")]
    Payload(String),
}

impl From<StateError> for Error {
    fn from(e: StateError) -> Self {
        Error::new(
            Kind::BadFmuState,
            format!("not a serialized state of this FMU: {e}"),
        )
    }
}

fn push_text(out: &mut Vec<u8>, s: &str) {
    out.extend_from_slice(&(s.len() as u16).to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}

/// The serialized state of `core`, made by the edition whose interface token is `token` (so
/// that a state of the FMI 2.0 edition is not taken by the 3.0 one, or the other way round).
pub fn to_bytes<M: Model>(core: &Core<M>, token: &str) -> Result<Vec<u8>, Error> {
    let payload = postcard::to_allocvec(core).map_err(|e| {
        Error::new(
            Kind::BadFmuState,
            format!("cannot serialize the state: {e}"),
        )
    })?;
    let (id, guid) = (M::INFO.model_identifier, token);
    let total = FIXED + 2 + id.len() + 2 + guid.len() + payload.len() + CRC;
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(total as u64).to_le_bytes());
    push_text(&mut out, id);
    push_text(&mut out, guid);
    out.extend_from_slice(&payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    debug_assert_eq!(out.len(), total);
    Ok(out)
}

/// Reads a length-prefixed text at `*at`, advancing it.
fn take_text<'a>(body: &'a [u8], at: &mut usize) -> Result<&'a [u8], StateError> {
    let truncated = || StateError::Payload("header text runs past the end".into());
    let len = body.get(*at..*at + 2).ok_or_else(truncated)?;
    let n = u16::from_le_bytes([len[0], len[1]]) as usize;
    let text = body.get(*at + 2..*at + 2 + n).ok_or_else(truncated)?;
    *at += 2 + n;
    Ok(text)
}

/// The core serialized in `data`, if `data` is exactly a state this FMU's edition `token`
/// wrote.
pub fn from_bytes<M: Model>(data: &[u8], token: &str) -> Result<Core<M>, StateError> {
    if data.len() < 16 || &data[..16] != MAGIC {
        return Err(StateError::NoHeader);
    }
    if data.len() < FIXED + CRC {
        return Err(StateError::Length {
            declared: 0,
            actual: data.len(),
        });
    }
    let found = u32::from_le_bytes(data[16..20].try_into().expect("4 bytes"));
    if found != FORMAT_VERSION {
        return Err(StateError::Version { found });
    }
    let declared = u64::from_le_bytes(data[20..28].try_into().expect("8 bytes"));
    if declared != data.len() as u64 {
        return Err(StateError::Length {
            declared,
            actual: data.len(),
        });
    }
    let (body, crc) = data.split_at(data.len() - CRC);
    if crc32fast::hash(body).to_le_bytes() != crc {
        return Err(StateError::Checksum);
    }
    let mut at = FIXED;
    let id = take_text(body, &mut at)?;
    if id != M::INFO.model_identifier.as_bytes() {
        return Err(StateError::OtherFmu {
            found: String::from_utf8_lossy(id).into_owned(),
        });
    }
    let guid = take_text(body, &mut at)?;
    if guid != token.as_bytes() {
        return Err(StateError::OtherInterface {
            found: String::from_utf8_lossy(guid).into_owned(),
        });
    }
    let (core, rest): (Core<M>, _) =
        postcard::take_from_bytes(&body[at..]).map_err(|e| StateError::Payload(e.to_string()))?;
    if !rest.is_empty() {
        return Err(StateError::Payload(format!(
            "{} bytes after the payload",
            rest.len()
        )));
    }
    if !core.values.fits(M::variables()) {
        return Err(StateError::Payload(
            "the values do not match this FMU's variable table".into(),
        ));
    }
    Ok(core)
}
