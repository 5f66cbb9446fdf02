//! spec §8: the car-like plant map and look-ahead control law with dual numbers, against central
//! finite differences of the same functions, and against the hand-derived pieces (`S`, `M*^-1`
//! of the definition `S^T M S`, `J`) that are a second way to the same numbers.

use crate::common;

use common::{assert_reduced_blocks, central, rel, unit, unit_derivatives};
use mobman_model::car_control::{split_inputs, CarController};
use mobman_model::car_dynamics::{self as car, CarParams, Q6};
use mobman_model::car_plant::evaluate;
use mobman_model::math::{directional, Dual};

/// The plant map `[state (10), tau (4)] -> [derivatives (10), outputs (19)]`,
/// in f64 or in dual numbers.
fn plant_dual<T: mobman_model::math::Real>(x: &[T; 14]) -> Result<[T; 29], ()> {
    let (state, tau) = (x[..10].try_into().unwrap(), x[10..].try_into().unwrap());
    let (d, o) = evaluate(&state, &tau, &CarParams::default()).map_err(|_| ())?;
    Ok(std::array::from_fn(
        |i| if i < 10 { d[i] } else { o[i - 10] },
    ))
}

fn plant(x: &[f64; 14]) -> [f64; 29] {
    plant_dual(x).unwrap()
}

/// A fixed pseudo-random sequence in [-1, 1].
struct Seq(f64);
impl Seq {
    fn next(&mut self) -> f64 {
        self.0 = (self.0 * 9301.0 + 0.49297).fract();
        2.0 * self.0 - 1.0
    }
}

fn point(s: &mut Seq) -> [f64; 14] {
    std::array::from_fn(|i| match i {
        0 | 1 => s.next(),
        2..=4 => 3.0 * s.next(),
        5 => 0.4 + 1.0 * s.next().abs(),
        6..10 => 2.0 * s.next(),
        _ => 5.0 * s.next(),
    })
}

fn best_fd<const N: usize, const M: usize>(
    f: impl Fn(&[f64; N]) -> [f64; M] + Copy,
    x: &[f64; N],
    j: usize,
    exact: &[f64; M],
) -> f64 {
    [1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6]
        .iter()
        .map(|&h| rel(&central(f, x, j, h), exact))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn car_plant_jacobian_matches_central_differences() {
    let mut s = Seq(0.377);
    for _ in 0..30 {
        let x = point(&mut s);
        for (j, exact) in unit_derivatives(&x, plant, plant_dual, 1e-14)
            .iter()
            .enumerate()
        {
            let best = best_fd(plant, &x, j, exact);
            assert!(best <= 1e-7, "direction {j}: best FD agreement {best:e}");
        }
    }
}

#[test]
fn car_plant_jacobian_blocks_are_s_and_the_inverse_of_s_transpose_m_s() {
    let p = CarParams::default();
    let mut s = Seq(0.123);
    for _ in 0..30 {
        let x = point(&mut s);
        let q = Q6::from_column_slice(&x[..6]);
        let jac = |j: usize| directional(&x, &unit(j), plant_dual).unwrap().1;
        let s_m = car::s_matrix(&q, &p);
        let m_inv = car::m_star(&q, &p).try_inverse().unwrap();
        assert_reduced_blocks(jac, &s_m, &m_inv, 1e-11);
        // Nothing depends on where the platform is, nor (for the dynamics) on its heading.
        for j in [0, 1] {
            assert!(jac(j)[..10].iter().all(|d| *d == 0.0));
        }
        assert!(
            jac(2)[6..10].iter().all(|d| d.abs() <= 1e-12),
            "v_dot independent of phi"
        );
    }
}

fn law_inputs(s: &mut Seq) -> [f64; 32] {
    std::array::from_fn(|i| {
        if i == 11 {
            -0.7 + 0.2 * s.next()
        } else {
            0.5 * s.next()
        }
    })
}

#[test]
fn car_control_law_jacobian_matches_central_differences() {
    let c = CarController::new(CarParams::default().paper_estimate());
    let f = |u: &[f64; 32]| {
        let (m, r) = split_inputs(u);
        let o = c.control(&m, &r).unwrap();
        [
            o.tau[0], o.tau[1], o.tau[2], o.tau[3], o.e[0], o.e[1], o.e[2], o.e[3], o.det_j,
        ]
    };
    let f_dual = |u: &[Dual; 32]| -> Result<[Dual; 9], ()> {
        let (m, r) = split_inputs(u);
        let o = c.control(&m, &r).map_err(|_| ())?;
        Ok([
            o.tau[0], o.tau[1], o.tau[2], o.tau[3], o.e[0], o.e[1], o.e[2], o.e[3], o.det_j,
        ])
    };
    let mut s = Seq(0.911);
    for _ in 0..20 {
        let u = law_inputs(&mut s);
        for (j, exact) in unit_derivatives(&u, f, f_dual, 1e-13).iter().enumerate() {
            let best = best_fd(f, &u, j, exact);
            assert!(best <= 1e-7, "input {j}: best FD agreement {best:e}");
        }
    }
}
