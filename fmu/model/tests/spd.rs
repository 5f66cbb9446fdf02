//! The fixed-size Cholesky solve against nalgebra's: the same bits, the same refusals.

use crate::common;

use common::{params, Rng};
use mobman_model::car_dynamics::{self, CarParams};
use mobman_model::dynamics;
use mobman_model::math::Dual;
use mobman_model::spd::cholesky_solve;
use nalgebra::{SMatrix, SVector};

/// nalgebra's answer, the reference.
fn nalgebra<T: mobman_model::math::Real, const N: usize>(
    m: &SMatrix<T, N, N>,
    b: &SVector<T, N>,
) -> Option<SVector<T, N>> {
    m.cholesky().map(|ch| ch.solve(b))
}

fn bits<const N: usize>(x: &SVector<f64, N>) -> [u64; N] {
    std::array::from_fn(|i| x[i].to_bits())
}

fn dual_bits<const N: usize>(x: &SVector<Dual, N>) -> [(u64, u64); N] {
    std::array::from_fn(|i| (x[i].re.to_bits(), x[i].eps.to_bits()))
}

/// `A A^T + shift I` with `A` uniform in [-1, 1]: positive definite for `shift > 0`, and for a
/// negative shift usually not.
fn random<const N: usize>(rng: &mut Rng, shift: f64) -> SMatrix<f64, N, N> {
    let a = SMatrix::<f64, N, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
    a * a.transpose() + SMatrix::identity() * shift
}

fn vector<const N: usize>(rng: &mut Rng) -> SVector<f64, N> {
    SVector::from_fn(|_, _| rng.uniform(-10.0, 10.0))
}

fn same_as_nalgebra<const N: usize>(m: &SMatrix<f64, N, N>, b: &SVector<f64, N>) {
    let (ours, theirs) = (cholesky_solve(m, b), nalgebra(m, b));
    assert_eq!(ours.map(|x| bits(&x)), theirs.map(|x| bits(&x)), "{m} {b}");
    if let Some(x) = ours.filter(|_| m.iter().all(|v| v.is_finite())) {
        assert!((m * x - b).norm() <= 1e-9 * (1.0 + b.norm()), "{m} {x}");
    }
    // Dual numbers along a random direction of the matrix and of the right-hand side.
    let mut rng = Rng::new(m[(0, 0)].to_bits());
    let md = SMatrix::<Dual, N, N>::from_fn(|r, c| Dual::new(m[(r, c)], rng.uniform(-1.0, 1.0)));
    let bd = SVector::<Dual, N>::from_fn(|r, _| Dual::new(b[r], rng.uniform(-1.0, 1.0)));
    let (ours, theirs) = (cholesky_solve(&md, &bd), nalgebra(&md, &bd));
    assert_eq!(ours.map(|x| dual_bits(&x)), theirs.map(|x| dual_bits(&x)));
}

fn sizes(rng: &mut Rng, shift: f64) {
    same_as_nalgebra(&random::<1>(rng, shift), &vector(rng));
    same_as_nalgebra(&random::<2>(rng, shift), &vector(rng));
    same_as_nalgebra(&random::<3>(rng, shift), &vector(rng));
    same_as_nalgebra(&random::<4>(rng, shift), &vector(rng));
    same_as_nalgebra(&random::<6>(rng, shift), &vector(rng));
}

#[test]
fn the_same_bits_as_nalgebra_on_positive_definite_matrices() {
    let mut rng = Rng::new(11);
    for i in 0..2000 {
        sizes(&mut rng, [1e-6, 0.1, 1.0, 100.0][i % 4]);
    }
}

#[test]
fn the_same_refusals_as_nalgebra() {
    let mut rng = Rng::new(12);
    let mut refused = 0;
    for _ in 0..2000 {
        let m = random::<4>(&mut rng, -0.5);
        refused += usize::from(cholesky_solve(&m, &vector(&mut rng)).is_none());
        sizes(&mut rng, -0.5);
    }
    assert!(
        refused > 100,
        "the negative shift made only {refused} indefinite"
    );
    let b = SVector::<f64, 4>::repeat(1.0);
    for bad in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (r, c) in [(0, 0), (2, 2), (3, 3), (2, 1)] {
            let mut m = SMatrix::<f64, 4, 4>::identity();
            m[(r, c)] = bad;
            same_as_nalgebra(&m, &b);
        }
    }
    same_as_nalgebra(&SMatrix::<f64, 4, 4>::zeros(), &b);
}

/// The matrices the plants really factor: `M*` along random motions of both platforms, with
/// right-hand sides of the size of `tau - V*`.
#[test]
fn the_same_bits_as_nalgebra_on_both_plants_reduced_inertia() {
    let mut rng = Rng::new(13);
    let (p, car) = (params(), CarParams::default());
    for _ in 0..500 {
        let (q, v_dot) = (rng.q(), rng.v_dot());
        let (m_star, v_star) = dynamics::m_star_v_star(&q, &v_dot, &p);
        same_as_nalgebra(&m_star, &(rng.v4(20.0) - v_star));
        let q6 =
            SVector::<f64, 6>::from_fn(|i, _| if i < 5 { q[i] } else { rng.uniform(-0.6, 0.6) });
        let (m_star, v_star) = car_dynamics::m_star_v_star(&q6, &v_dot, &car);
        same_as_nalgebra(&m_star, &(rng.v4(20.0) - v_star));
    }
}
