//! The core both FMI front-ends (`mobman-fmi2`, `mobman-fmi3`) share; it knows no physics and
//! no C signature. An FMU crate implements [`Model`] over a variable table made with
//! [`variables!`]; each front-end's export macro then exports that standard's C API for it.
//!
//! Here: the instance and its values, the checks of every argument, the operations both
//! standards' calls come down to ([`ops`]), logging through the importer's callback, the
//! checked FMU-state format, the unwind guard, and what both XML dialects share.

pub mod api;
pub mod edition;
pub mod error;
pub mod exports;
pub mod guard;
pub mod instance;
pub mod logger;
pub mod model;
pub mod ops;
pub mod serialize;
pub mod state;
pub mod uri;
pub mod variables;
pub mod xml;

pub use edition::Edition;
pub use error::{Error, Kind, Result};
pub use logger::Logger;
pub use model::{Model, Values};
pub use variables::{Causality, Deps, ModelInfo, Start, Variability, Variable};

/// The outcome of a call, both standards' statuses without FMI 2.0's `Pending` (steps are
/// synchronous); worse is greater.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}
