//! Physical parameters of the differential-drive mobile manipulator (spec §1, Table I).

use serde::{Deserialize, Serialize};

/// Masses, inertias and lengths of the mobile manipulator.
///
/// Field names follow the paper; serialized names are exactly the spec's (`J_0`, `l_G`, ...).
/// The plant holds the true values, the controller its estimates: two values of this type.
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// Platform mass (kg).
    pub m_0: f64,
    /// Upper-arm mass (kg).
    pub m_1: f64,
    /// Forearm mass (kg).
    pub m_2: f64,
    /// Platform moment of inertia about its centre of mass G (kg m2).
    pub J_0: f64,
    /// Upper-arm moment of inertia about its centre of mass (kg m2).
    pub J_1: f64,
    /// Forearm moment of inertia about its centre of mass (kg m2).
    pub J_2: f64,
    /// Driven-wheel radius (m).
    pub r: f64,
    /// Wheel track (m).
    pub b: f64,
    /// Distance from G (axle midpoint) forward to the arm base F (m).
    #[serde(rename = "l_G")]
    pub l_g: f64,
    /// Upper-arm length (m).
    pub l_1: f64,
    /// Forearm length (m).
    pub l_2: f64,
    /// Shoulder to upper-arm centre of mass (m).
    pub l_c1: f64,
    /// Elbow to forearm centre of mass (m).
    pub l_c2: f64,
}

/// Why a parameter set was refused; each variant names the field at fault (spec names).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ParamError {
    #[error("parameter {field} = {} is not finite", ryu::Buffer::new().format(*.value))]
    NotFinite { field: &'static str, value: f64 },
    #[error("parameter {field} = {} must be > 0 (a mass, inertia, length or radius)", ryu::Buffer::new().format(*.value))]
    NotPositive { field: &'static str, value: f64 },
    #[error("parameter {field} = 0 makes J_a singular (the arm base on the wheel axle, Eq. 3)")]
    Singular { field: &'static str },
    #[error("parameter {field} = {} is outside its physical range [{}, {}]", ryu::Buffer::new().format(*.value), ryu::Buffer::new().format(*.min), ryu::Buffer::new().format(*.max))]
    OutOfRange {
        field: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
}

impl Default for Params {
    /// spec §1 values.
    fn default() -> Self {
        Self::from_array(Self::DEFAULTS)
    }
}

impl Params {
    /// spec names of the fields, in declaration order (the order of [`Params::to_array`]).
    pub const NAMES: [&'static str; 13] = [
        "m_0", "m_1", "m_2", "J_0", "J_1", "J_2", "r", "b", "l_G", "l_1", "l_2", "l_c1", "l_c2",
    ];

    /// spec §1 values, in the order of [`Params::NAMES`].
    pub const DEFAULTS: [f64; 13] = [
        50.0, 4.0, 3.5, 1.417, 0.030, 0.036, 0.10, 0.30, 0.25, 0.30, 0.35, 0.15, 0.175,
    ];

    /// SI units of the fields, in the order of [`Params::NAMES`].
    pub const UNITS: [&'static str; 13] = [
        "kg", "kg", "kg", "kg.m2", "kg.m2", "kg.m2", "m", "m", "m", "m", "m", "m", "m",
    ];

    /// One-line meaning of each field, in the order of [`Params::NAMES`].
    pub const DESCRIPTIONS: [&'static str; 13] = [
        "Platform mass",
        "Upper-arm mass",
        "Forearm mass",
        "Platform moment of inertia about its centre of mass G",
        "Upper-arm moment of inertia about its centre of mass",
        "Forearm moment of inertia about its centre of mass",
        "Driven-wheel radius",
        "Wheel track (distance between the driven wheels)",
        "Distance from G (wheel-axle midpoint) forward to the arm base F",
        "Upper-arm length",
        "Forearm length",
        "Shoulder to upper-arm centre of mass",
        "Elbow to forearm centre of mass",
    ];

    /// Physical range `[min, max]` of each field, in the order of [`Params::NAMES`]: what
    /// [`Params::validate`] enforces and the FMUs declare as `min`/`max`. The minimum keeps
    /// `M*` and `J_a` well away from singular; the maximum keeps every product of the
    /// dynamics finite in `f64` (masses up to 100 t, lengths up to 100 m).
    pub const RANGES: [(f64, f64); 13] = [
        (MIN_MASS, MAX_MASS),
        (MIN_MASS, MAX_MASS),
        (MIN_MASS, MAX_MASS),
        (MIN_INERTIA, MAX_INERTIA),
        (MIN_INERTIA, MAX_INERTIA),
        (MIN_INERTIA, MAX_INERTIA),
        LENGTH_RANGE,
        LENGTH_RANGE,
        LENGTH_RANGE,
        LENGTH_RANGE,
        LENGTH_RANGE,
        LENGTH_RANGE,
        LENGTH_RANGE,
    ];

    /// The values in the order of [`Params::NAMES`].
    pub fn to_array(&self) -> [f64; 13] {
        [
            self.m_0, self.m_1, self.m_2, self.J_0, self.J_1, self.J_2, self.r, self.b, self.l_g,
            self.l_1, self.l_2, self.l_c1, self.l_c2,
        ]
    }

    /// Inverse of [`Params::to_array`]; not validated.
    pub const fn from_array(a: [f64; 13]) -> Self {
        Params {
            m_0: a[0],
            m_1: a[1],
            m_2: a[2],
            J_0: a[3],
            J_1: a[4],
            J_2: a[5],
            r: a[6],
            b: a[7],
            l_g: a[8],
            l_1: a[9],
            l_2: a[10],
            l_c1: a[11],
            l_c2: a[12],
        }
    }

    /// The value of the field with spec name `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        let i = Self::NAMES.iter().position(|n| *n == name)?;
        Some(self.to_array()[i])
    }

    /// Sets the field with spec name `name`; `false` if there is none.
    pub fn set(&mut self, name: &str, value: f64) -> bool {
        let Some(i) = Self::NAMES.iter().position(|n| *n == name) else {
            return false;
        };
        let mut a = self.to_array();
        a[i] = value;
        *self = Self::from_array(a);
        true
    }

    /// Every field multiplied by `1 + rel[i]` (relative errors, in the order of [`Params::NAMES`]).
    pub fn scaled(&self, rel: &[f64; 13]) -> Self {
        let mut a = self.to_array();
        for (v, e) in a.iter_mut().zip(rel) {
            *v *= 1.0 + e;
        }
        Self::from_array(a)
    }

    /// The controller's estimates of spec §2's 3-5 % parameter-error case (Figs. 9-11).
    pub fn paper_estimate(&self) -> Self {
        self.scaled(&PAPER_RELATIVE_ERRORS)
    }

    /// Refuses non-physical values: non-finite, `<= 0`, `l_G = 0` (singular `J_a`), and
    /// anything outside [`Params::RANGES`].
    pub fn validate(&self) -> Result<(), ParamError> {
        let fields = Self::NAMES.into_iter().zip(self.to_array());
        for ((field, value), (min, max)) in fields.zip(Self::RANGES) {
            if !value.is_finite() {
                return Err(ParamError::NotFinite { field, value });
            }
            if field == "l_G" && value == 0.0 {
                return Err(ParamError::Singular { field });
            }
            if value <= 0.0 {
                return Err(ParamError::NotPositive { field, value });
            }
            if !(min..=max).contains(&value) {
                return Err(ParamError::OutOfRange {
                    field,
                    value,
                    min,
                    max,
                });
            }
        }
        Ok(())
    }
}

/// Smallest mass (kg) a body may have.
pub const MIN_MASS: f64 = 1e-6;
/// Largest mass (kg).
pub const MAX_MASS: f64 = 1e5;
/// Smallest moment of inertia (kg m2).
pub const MIN_INERTIA: f64 = 1e-9;
/// Largest moment of inertia (kg m2).
pub const MAX_INERTIA: f64 = 1e5;
/// Smallest length or radius (m).
pub const MIN_LENGTH: f64 = 1e-4;
/// Largest length or radius (m).
pub const MAX_LENGTH: f64 = 100.0;
/// Range of every length and radius (m).
pub const LENGTH_RANGE: (f64, f64) = (MIN_LENGTH, MAX_LENGTH);

/// spec §2: `m_0 +5%, m_1 -3%, m_2 +4%, J_0 -5%, J_1 +3%, J_2 -4%, r +3%, b -3%, l_G +4%,
/// l_1 -3%, l_2 +3%, l_c1 -3%, l_c2 +3%`.
pub const PAPER_RELATIVE_ERRORS: [f64; 13] = [
    0.05, -0.03, 0.04, -0.05, 0.03, -0.04, 0.03, -0.03, 0.04, -0.03, 0.03, -0.03, 0.03,
];
