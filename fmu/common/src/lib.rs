//! Glue shared by the plant and controller FMUs: the 13 model parameters (SPEC §1) as the first
//! rows (value references 0..12) of their variable tables, read back as one `Params`.

use mobman_fmi2::{Values, Variable};
use mobman_model::{ParamError, Params};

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

/// Number of model-parameter rows at the head of a table.
pub const N_PARAMS: u32 = 13;

/// The parameter rows, value references `0..13`, with SPEC names, units and defaults.
pub fn parameter_rows(description_prefix: &'static str) -> Vec<Variable> {
    let defaults = Params::default().to_array();
    (0..N_PARAMS as usize)
        .map(|i| {
            let mut v = Variable::parameter(
                Params::NAMES[i],
                i as u32,
                defaults[i],
                Params::UNITS[i],
                Params::DESCRIPTIONS[i],
            );
            if !description_prefix.is_empty() {
                v.description = leak(format!(
                    "{description_prefix}{}",
                    Params::DESCRIPTIONS[i].to_lowercase()
                ));
            }
            v
        })
        .collect()
}

fn leak(s: String) -> &'static str {
    // Built once per process for the static table.
    Box::leak(s.into_boxed_str())
}

/// The parameters as currently set, validated.
pub fn params(v: &Values) -> Result<Params, ParamError> {
    let p = Params::from_array(v.reals::<13>(0u32));
    p.validate().map(|_| p)
}

#[cfg(test)]
mod tests {
    #[test]
    fn value_references_follow_the_names() {
        let rows = super::parameter_rows("");
        for (i, vr) in super::vr::ALL.iter().enumerate() {
            assert_eq!(*vr as usize, i);
            assert_eq!(rows[i].name, mobman_model::Params::NAMES[i]);
        }
        assert_eq!(rows[super::vr::l_G as usize].name, "l_G");
        assert_eq!(rows[super::vr::l_2 as usize].name, "l_2");
    }
}
