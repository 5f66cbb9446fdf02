//! What identifies the FMU's interface: the value reference of `time` and the instantiation
//! token, which the model description states and `fmi3Instantiate*` checks (one function for
//! both, so that they cannot disagree).

use mobman_fmi::xml as x;
use mobman_fmi::Model;

/// The value reference of the independent variable `time`: the row after the table.
pub fn time_vr<M: Model>() -> u32 {
    M::variables().len() as u32
}

/// The instantiation token: a name-based UUID (v5) of the 3.0 interface (the table and the
/// time variable), so it differs from the 2.0 edition's GUID and changes with the interface.
pub fn instantiation_token<M: Model>() -> String {
    x::uuid_of(&format!(
        "fmi3\n{}time;{};independent;continuous;Float64;;;;s;\n",
        x::interface_text::<M>(),
        time_vr::<M>()
    ))
}
