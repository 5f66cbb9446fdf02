//! The linear-in-parameters form against the dynamics and kinematics the plants integrate:
//! `sum pi_j terms_j = (M*, V*)` at random states and random parameters, the momentum form's
//! `W = V* - M*_dot v` against a central difference of `M*` along the motion, and the
//! kinematic columns against `S(q) v`.

use crate::common;

use common::Rng;
use mobman_model::car_dynamics::{self as car, CarParams, Q6};
use mobman_model::dynamics;
use mobman_model::identification::{arm_terms, assemble, Identifiable};
use mobman_model::{Params, Q, V4};
use nalgebra::{Matrix4, Vector4};

/// Parameters anywhere in +-30 % of the spec's.
fn drawn<P: Copy>(rng: &mut Rng, nominal: &[f64], from: impl Fn(&[f64]) -> P) -> P {
    let a: Vec<f64> = nominal.iter().map(|x| x * rng.uniform(0.7, 1.3)).collect();
    from(&a)
}

fn diff_params(rng: &mut Rng) -> Params {
    drawn(rng, &Params::DEFAULTS, |a| {
        Params::from_array(a.try_into().unwrap())
    })
}

fn car_params(rng: &mut Rng) -> CarParams {
    drawn(rng, &CarParams::DEFAULTS, |a| {
        CarParams::from_array(a.try_into().unwrap())
    })
}

fn car_q(rng: &mut Rng) -> Q6 {
    let q = rng.q();
    Q6::from_column_slice(&[q[0], q[1], q[2], rng.uniform(-1.2, 1.2), q[3], q[4]])
}

fn close(a: &Matrix4<f64>, b: &Matrix4<f64>, tol: f64) -> bool {
    (a - b).amax() <= tol * b.amax().max(1.0)
}

fn close4(a: &Vector4<f64>, b: &Vector4<f64>, tol: f64) -> bool {
    (a - b).amax() <= tol * b.amax().max(1.0)
}

#[test]
fn the_base_parameters_terms_add_up_to_the_reduced_dynamics() {
    let mut rng = Rng::new(31);
    for _ in 0..200 {
        let p = diff_params(&mut rng);
        let (q, v) = (rng.q(), rng.v_dot());
        let (ms, vs) = dynamics::m_star_v_star(&q, &v, &p);
        let (m, w) = assemble(&p.terms(q.as_slice(), &v), &p.base());
        assert!(close(&m, &ms, 1e-13), "M*: {m} vs {ms}");
        assert!(close4(&w, &vs, 1e-13), "V*: {w} vs {vs}");

        let p = car_params(&mut rng);
        let q = car_q(&mut rng);
        let (ms, vs) = car::m_star_v_star(&q, &v, &p);
        let (m, w) = assemble(&p.terms(q.as_slice(), &v), &p.base());
        assert!(close(&m, &ms, 1e-13), "car M*: {m} vs {ms}");
        assert!(close4(&w, &vs, 1e-13), "car V*: {w} vs {vs}");
    }
}

#[test]
fn the_regressor_times_the_base_parameters_is_the_inverse_dynamics() {
    let mut rng = Rng::new(32);
    for _ in 0..100 {
        let p = diff_params(&mut rng);
        let (q, v, a) = (rng.q(), rng.v_dot(), rng.v4(20.0));
        let (ms, vs) = dynamics::m_star_v_star(&q, &v, &p);
        let y = p.regressor(q.as_slice(), &v, &a);
        let tau: V4 = y.iter().zip(p.base()).map(|(c, pi)| c * pi).sum();
        assert!(close4(&tau, &(ms * a + vs), 1e-13));
    }
}

/// `M*_dot v` by a central difference of `M*` along `q_dot = S v`.
fn m_star_dot_v(m_star: impl Fn(&[f64]) -> Matrix4<f64>, q: &[f64], q_dot: &[f64], v: &V4) -> V4 {
    let h = 1e-6;
    let at = |s: f64| -> Vec<f64> { q.iter().zip(q_dot).map(|(x, d)| x + s * d).collect() };
    (m_star(&at(h)) - m_star(&at(-h))) * v / (2.0 * h)
}

#[test]
fn the_momentum_form_is_the_derivative_of_the_momentum_and_the_rest() {
    let mut rng = Rng::new(33);
    for _ in 0..100 {
        let p = diff_params(&mut rng);
        let (q, v) = (rng.q(), rng.v_dot());
        let (pj, wj) = p.momentum(q.as_slice(), &v);
        let pi = p.base();
        let momentum: V4 = pj.iter().zip(&pi).map(|(c, x)| c * *x).sum();
        let w: V4 = wj.iter().zip(&pi).map(|(c, x)| c * *x).sum();
        assert!(close4(&momentum, &(dynamics::m_star(&q, &p) * v), 1e-13));
        let q_dot = p.q_dot(q.as_slice(), &v);
        let m_star = |x: &[f64]| dynamics::m_star(&Q::from_column_slice(x), &p);
        let expected =
            dynamics::v_star(&q, &v, &p) - m_star_dot_v(m_star, q.as_slice(), &q_dot, &v);
        assert!(close4(&w, &expected, 1e-7), "W: {w} vs {expected}");

        let p = car_params(&mut rng);
        let q = car_q(&mut rng);
        let (pj, wj) = p.momentum(q.as_slice(), &v);
        let pi = p.base();
        let momentum: V4 = pj.iter().zip(&pi).map(|(c, x)| c * *x).sum();
        let w: V4 = wj.iter().zip(&pi).map(|(c, x)| c * *x).sum();
        assert!(close4(&momentum, &(car::m_star(&q, &p) * v), 1e-12));
        let q_dot = p.q_dot(q.as_slice(), &v);
        let m_star = |x: &[f64]| car::m_star(&Q6::from_column_slice(x), &p);
        let expected = car::v_star(&q, &v, &p) - m_star_dot_v(m_star, q.as_slice(), &q_dot, &v);
        assert!(close4(&w, &expected, 1e-7), "car W: {w} vs {expected}");
    }
}

#[test]
fn the_kinematic_columns_give_the_platform_rates_and_the_arm_reach() {
    let mut rng = Rng::new(34);
    for _ in 0..100 {
        let p = diff_params(&mut rng);
        let (q, v) = (rng.q(), rng.v_dot());
        let rates: nalgebra::Vector3<f64> = <Params as Identifiable>::rate_terms(q.as_slice(), &v)
            .iter()
            .zip(p.kinematic())
            .map(|(c, k)| c * k)
            .sum();
        let q_dot = dynamics::s_matrix(&q, &p) * v;
        assert!((rates - q_dot.fixed_rows::<3>(0)).amax() <= 1e-13 * q_dot.amax());

        let [u1, u2] = arm_terms(q[2], q[3], q[4]);
        let reach = u1 * p.l_1 + u2 * p.l_2;
        let x = mobman_model::diff_drive::forward_kinematics(&q, &p);
        let e_minus_f = nalgebra::Vector2::new(x[0] - x[2], x[1] - x[3]);
        assert!((reach - e_minus_f).amax() <= 1e-14);

        let p = car_params(&mut rng);
        let q = car_q(&mut rng);
        let rates: nalgebra::Vector3<f64> =
            <CarParams as Identifiable>::rate_terms(q.as_slice(), &v)
                .iter()
                .zip(p.kinematic())
                .map(|(c, k)| c * k)
                .sum();
        let q_dot = car::s_matrix(&q, &p) * v;
        assert!((rates - q_dot.fixed_rows::<3>(0)).amax() <= 1e-13 * q_dot.amax().max(1.0));
    }
}

#[test]
fn the_names_match_the_columns() {
    let p = Params::default();
    let (q, v) = (Rng::new(1).q(), V4::new(1.0, 2.0, 0.5, -0.5));
    assert_eq!(p.terms(q.as_slice(), &v).len(), Params::BASE.len());
    assert_eq!(p.base().len(), Params::BASE.len());
    assert_eq!(p.kinematic().len(), Params::KINEMATIC.len());
    let c = CarParams::default();
    let q6 = Q6::from_column_slice(&[0.0, 0.0, 0.3, 0.2, 0.4, 0.5]);
    assert_eq!(c.terms(q6.as_slice(), &v).len(), CarParams::BASE.len());
    assert_eq!(c.base().len(), CarParams::BASE.len());
    assert_eq!(c.kinematic().len(), CarParams::KINEMATIC.len());
}
