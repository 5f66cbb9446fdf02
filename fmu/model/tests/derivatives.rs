//! Issue 13: the exact derivatives the model gives with dual numbers, against central finite
//! differences of the same functions over a sweep of step sizes, and against the hand-derived
//! pieces (`S`, `M*^-1`, `S_dot`, `J1`) that are a second, independent way to the same numbers.

use crate::common;

use common::{assert_reduced_blocks, central, params, rel, unit, unit_derivatives, Rng};
use mobman_model::math::{directional, Dual};
use mobman_model::plant::evaluate;
use mobman_model::{diff_drive, dynamics, Controller, V4};

/// The plant map `[state (9), tau (4)] -> [derivatives (9), outputs (18)]`,
/// in f64 or in dual numbers.
fn plant_dual<T: mobman_model::math::Real>(x: &[T; 13]) -> Result<[T; 27], ()> {
    let (state, tau) = (x[..9].try_into().unwrap(), x[9..].try_into().unwrap());
    let (d, o) = evaluate(&state, &tau, &params()).map_err(|_| ())?;
    Ok(std::array::from_fn(|i| if i < 9 { d[i] } else { o[i - 9] }))
}

fn plant(x: &[f64; 13]) -> [f64; 27] {
    plant_dual(x).unwrap()
}

fn random_point(rng: &mut Rng) -> [f64; 13] {
    let (q, v, tau) = (rng.q(), rng.v_dot(), rng.v4(20.0));
    std::array::from_fn(|i| match i {
        0..5 => q[i],
        5..9 => v[i - 5],
        _ => tau[i - 9],
    })
}

#[test]
fn plant_jacobian_matches_central_differences_falling_as_h_squared() {
    let mut rng = Rng::new(13);
    let steps = [1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6];
    let mut worst_best = 0.0f64;
    for _ in 0..40 {
        let x = random_point(&mut rng);
        for (j, exact) in unit_derivatives(&x, plant, plant_dual, 1e-14)
            .iter()
            .enumerate()
        {
            let errors: Vec<f64> = steps
                .iter()
                .map(|&h| rel(&central(plant, &x, j, h), exact))
                .collect();
            let best = errors.iter().cloned().fold(f64::INFINITY, f64::min);
            worst_best = worst_best.max(best);
            assert!(
                best <= 1e-7,
                "direction {j}: best FD agreement {best:e} ({errors:?})"
            );
            // Truncation regime: tenfold smaller steps, about hundredfold smaller error.
            if errors[0] > 1e-6 {
                let ratio = errors[0] / errors[2];
                assert!(
                    (30.0..300.0).contains(&ratio),
                    "direction {j}: h^2 ratio {ratio} ({errors:?})"
                );
            }
        }
    }
    println!("plant: worst best-step FD agreement {worst_best:.2e} (relative)");
}

#[test]
fn plant_jacobian_blocks_are_the_hand_derived_matrices() {
    let p = params();
    let mut rng = Rng::new(31);
    for _ in 0..50 {
        let x = random_point(&mut rng);
        let q = mobman_model::Q::from_column_slice(&x[..5]);
        let v_dot = V4::from_column_slice(&x[5..9]);
        let jac = |j: usize| directional(&x, &unit(j), plant_dual).unwrap().1;
        let s = dynamics::s_matrix(&q, &p);
        let m_inv = dynamics::m_star(&q, &p).try_inverse().unwrap();
        let s_dot_phi = dynamics::s_dot(&q, 1.0, &p) * v_dot;
        let j1 = diff_drive::j1(&q, &p);
        assert_reduced_blocks(jac, &s, &m_inv, 1e-12);
        // d q_dot / d phi = dS/dphi v_dot (the hand-derived S_dot at phi_dot = 1).
        let col_phi = jac(2);
        for i in 0..5 {
            assert!((col_phi[i] - s_dot_phi[i]).abs() <= 1e-13 * s_dot_phi.amax().max(1.0));
        }
        // Along q_dot = S u the operational outputs move by J1 u (Eqs. 4-6).
        let u = rng.v4(1.0);
        let qd = s * u;
        let mut dir = [0.0; 13];
        dir[..5].copy_from_slice(qd.as_slice());
        let moved = directional(&x, &dir, plant_dual).unwrap().1;
        let want = j1 * u;
        for i in 0..4 {
            assert!(
                (moved[9 + i] - want[i]).abs() <= 1e-13 * want.amax().max(1.0),
                "x along S u"
            );
        }
    }
}

fn controller_inputs(rng: &mut Rng) -> [f64; 27] {
    let q = rng.q();
    std::array::from_fn(|i| match i {
        10 => q[4],
        8 => q[2],
        9 => q[3],
        _ => rng.uniform(-1.0, 1.0),
    })
}

fn control<T: mobman_model::math::Real>(c: &Controller, u: &[T; 27]) -> [T; 9] {
    let (m, r) = mobman_model::controller::split_inputs(u);
    let o = c.control(&m, &r);
    [
        o.tau[0], o.tau[1], o.tau[2], o.tau[3], o.e[0], o.e[1], o.e[2], o.e[3], o.det_j_a,
    ]
}

#[test]
fn controller_jacobian_matches_central_differences() {
    let c = Controller::new(params().paper_estimate());
    let mut rng = Rng::new(23);
    let steps = [1e-3, 1e-4, 1e-5, 1e-6];
    for _ in 0..40 {
        let u = controller_inputs(&mut rng);
        let f = |x: &[f64; 27]| control(&c, x);
        let f_dual = |x: &[Dual; 27]| Ok(control(&c, x));
        for (j, exact) in unit_derivatives(&u, f, f_dual, 1e-14).iter().enumerate() {
            let best = steps
                .iter()
                .map(|&h| rel(&central(f, &u, j, h), exact))
                .fold(f64::INFINITY, f64::min);
            assert!(best <= 1e-7, "input {j}: {best:e}");
        }
        // The error is x_d - x: exactly -1 along x, +1 along x_d, per axis.
        let along = |j: usize| directional(&u, &unit(j), f_dual).unwrap().1;
        for a in 0..4 {
            assert_eq!(along(a)[4 + a], -1.0);
            assert_eq!(along(15 + a)[4 + a], 1.0);
        }
    }
}
