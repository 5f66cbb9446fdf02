//! The FMU's GUID, which the model description states and `fmi2Instantiate` checks: one
//! function for both, so that they cannot disagree.

use mobman_fmi::xml as x;
use mobman_fmi::Model;

/// The GUID: a name-based UUID (v5) of the interface, so it changes whenever the interface does.
pub fn guid<M: Model>() -> String {
    x::uuid_of(&x::interface_text::<M>())
}
