//! What the FMU crates share: the role adapters ([`plant::PlantFmu`],
//! [`controller::ControllerFmu`], [`source::SourceFmu`]), which implement the core's `Model`
//! once for every platform,
//! and the 13 model parameters (spec §1), or the car platform's 14 (spec §8), as the first rows
//! of their variable tables, read back as one `Params` or `CarParams`.

pub mod controller;
pub mod plant;
pub mod plant_map;
pub mod source;
pub mod step;
pub mod tables;

use mobman_fmi::{Error, Values, Variable};
use mobman_model::car_dynamics::CarParams;
use mobman_model::Params;

/// Value references of the parameter rows (the index in `Params::NAMES`).
#[allow(non_upper_case_globals)]
pub mod vr {
    pub const m_0: u32 = 0;
    pub const m_1: u32 = 1;
    pub const m_2: u32 = 2;
    pub const J_0: u32 = 3;
    pub const J_1: u32 = 4;
    pub const J_2: u32 = 5;
    pub const r: u32 = 6;
    pub const b: u32 = 7;
    pub const l_G: u32 = 8;
    pub const l_1: u32 = 9;
    pub const l_2: u32 = 10;
    pub const l_c1: u32 = 11;
    pub const l_c2: u32 = 12;
    /// All of them.
    pub const ALL: [u32; 13] = [
        m_0, m_1, m_2, J_0, J_1, J_2, r, b, l_G, l_1, l_2, l_c1, l_c2,
    ];
}

/// `[first, first + 1, ..., first + N - 1]`: the value references of `N` consecutive rows
/// (a controller's torques depend on every input, a plan on every parameter).
pub const fn rows<const N: usize>(first: u32) -> [u32; N] {
    let mut a = [0u32; N];
    let mut i = 0;
    while i < N {
        a[i] = first + i as u32;
        i += 1;
    }
    a
}

/// The value references of `parts`, one after the other (a state vector, what an acceleration
/// depends on), at compile time.
pub const fn cat<const N: usize>(parts: &[&[u32]]) -> [u32; N] {
    let mut a = [0u32; N];
    let (mut n, mut p) = (0, 0);
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            a[n] = parts[p][i];
            n += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(
        n == N,
        "N must be the number of value references in the parts"
    );
    a
}

/// Number of model-parameter rows at the head of a table.
pub const N_PARAMS: u32 = 13;

/// Parameter rows `0..H` from a parameter set's names, defaults, ranges, units and meanings.
const fn parameter_rows_of<const H: usize>(
    names: &[&'static str; H],
    defaults: &[f64; H],
    ranges: &[(f64, f64); H],
    units: &[&'static str; H],
    descriptions: &[&'static str; H],
) -> [Variable; H] {
    let mut rows = [Variable::parameter("", 0, 0.0, "", ""); H];
    let mut i = 0;
    while i < H {
        rows[i] = Variable::bounded_parameter(
            names[i],
            i as u32,
            defaults[i],
            ranges[i].0,
            ranges[i].1,
            units[i],
            descriptions[i],
        );
        i += 1;
    }
    rows
}

/// The parameter rows, value references `0..13`, with the spec's names, units, defaults and the
/// physical ranges the model enforces.
pub const fn parameter_rows() -> [Variable; 13] {
    parameter_rows_of(
        &Params::NAMES,
        &Params::DEFAULTS,
        &Params::RANGES,
        &Params::UNITS,
        &Params::DESCRIPTIONS,
    )
}

/// The car-like FMUs' parameter rows (spec §8), value references `0..14`.
pub const fn car_parameter_rows() -> [Variable; 14] {
    parameter_rows_of(
        &CarParams::NAMES,
        &CarParams::DEFAULTS,
        &CarParams::RANGES,
        &CarParams::UNITS,
        &CarParams::DESCRIPTIONS,
    )
}

/// `head` then `tail`, at compile time, so the table needs no heap (nothing to leak when the
/// library is unloaded).
const fn join<const H: usize, const N: usize>(
    head: [Variable; H],
    tail: &[Variable],
) -> [Variable; N] {
    assert!(
        N == H + tail.len(),
        "N must be the head's rows + the number of rows"
    );
    let mut out = [head[0]; N];
    let mut i = 0;
    while i < N {
        out[i] = if i < H { head[i] } else { tail[i - H] };
        i += 1;
    }
    out
}

/// A whole table: the parameter rows, then `tail` (whose first value reference is 13).
pub const fn table<const N: usize>(tail: &[Variable]) -> [Variable; N] {
    join(parameter_rows(), tail)
}

/// A car-like table: its 14 parameter rows, then `tail` (first value reference 14).
pub const fn car_table<const N: usize>(tail: &[Variable]) -> [Variable; N] {
    join(car_parameter_rows(), tail)
}

/// Number of car-like parameter rows at the head of a car table.
pub const N_CAR_PARAMS: u32 = 14;

/// A parameter set read from the first rows of a table and validated.
pub trait TableParams: Sized {
    fn read(v: &Values) -> Result<Self, Error>;
}

impl TableParams for Params {
    fn read(v: &Values) -> Result<Self, Error> {
        params(v)
    }
}

impl TableParams for CarParams {
    fn read(v: &Values) -> Result<Self, Error> {
        car_params(v)
    }
}

/// The car-like parameters as currently set, validated (refused naming the parameter at fault).
pub fn car_params(v: &Values) -> Result<CarParams, Error> {
    let p = CarParams::from_array(v.reals::<14>(0u32));
    p.validate()
        .map(|_| p)
        .map_err(|e| Error::refused(e.to_string()))
}

/// The parameters as currently set, validated (refused naming the parameter at fault).
pub fn params(v: &Values) -> Result<Params, Error> {
    let p = Params::from_array(v.reals::<13>(0u32));
    p.validate()
        .map(|_| p)
        .map_err(|e| Error::refused(e.to_string()))
}

#[cfg(test)]
mod tests {
    #[test]
    fn value_references_follow_the_names() {
        let rows = super::parameter_rows();
        for (i, vr) in super::vr::ALL.iter().enumerate() {
            assert_eq!(*vr as usize, i);
            assert_eq!(rows[i].name, mobman_model::Params::NAMES[i]);
        }
        assert_eq!(rows[super::vr::l_G as usize].name, "l_G");
        assert_eq!(rows[super::vr::l_2 as usize].name, "l_2");
    }
}
