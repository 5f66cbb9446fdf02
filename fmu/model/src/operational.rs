//! The reduced dynamics in operational space (Eq. 22): `M_bar x_ddot + V_bar = J1^-T tau`.

use crate::{diff_drive, dynamics, Params, M4, Q, V4};

/// `J1^-1`, or `None` where `J1` is singular (Eq. 12).
fn j1_inverse(q: &Q, p: &Params) -> Option<M4> {
    diff_drive::j1(q, p).try_inverse()
}

/// `M_bar = J1^-T M* J1^-1`; `None` at a singularity of `J1`.
pub fn m_bar(q: &Q, p: &Params) -> Option<M4> {
    let ji = j1_inverse(q, p)?;
    Some(ji.transpose() * dynamics::m_star(q, p) * ji)
}

/// `V_bar = J1^-T V* - M_bar J1_dot v_dot` (spec §1); `None` at a singularity of `J1`.
pub fn v_bar(q: &Q, v_dot: &V4, p: &Params) -> Option<V4> {
    let ji = j1_inverse(q, p)?;
    let mb = ji.transpose() * dynamics::m_star(q, p) * ji;
    Some(
        ji.transpose() * dynamics::v_star(q, v_dot, p)
            - mb * diff_drive::j1_dot(q, v_dot, p) * v_dot,
    )
}
