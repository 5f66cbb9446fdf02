//! The model-based controller (Eqs. 22-28): both formulations, the error dynamics it imposes,
//! and its behaviour at the arm singularity.

use crate::common;

use common::{params, Rng};
use mobman_model::controller::{error_disturbance, DAMPING_THRESHOLD};
use mobman_model::{
    diff_drive, dynamics, operational, Controller, Measurement, Params, PlantOutputs, PlantState,
    Reference, Q, V4,
};

fn measure(q: &Q, v: &V4, p: &Params) -> Measurement {
    PlantOutputs::new(&PlantState { q: *q, v_dot: *v }, p).measurement()
}

fn reference(rng: &mut Rng, m: &Measurement) -> Reference {
    Reference {
        x: m.x + rng.v4(0.05),
        x_dot: m.x_dot + rng.v4(0.2),
        x_ddot: rng.v4(1.0),
    }
}

/// A random motion of the plant `truth`, its measurement, a reference near it, and the
/// accelerations `x_ddot = J1 v_ddot + J1_dot v` the law's torques give there.
fn applied(rng: &mut Rng, ctl: &Controller, truth: &Params) -> (Q, V4, Measurement, Reference, V4) {
    let (q, v) = (rng.q(), rng.v_dot());
    let m = measure(&q, &v, truth);
    let r = reference(rng, &m);
    let tau = ctl.control(&m, &r).tau;
    let v_ddot = dynamics::forward_dynamics(&q, &v, &tau, truth).unwrap();
    let x_ddot = diff_drive::j1(&q, truth) * v_ddot + diff_drive::j1_dot(&q, &v, truth) * v;
    (q, v, m, r, x_ddot)
}

#[test]
fn control_law_equals_the_paper_form_through_m_bar_and_v_bar() {
    let mut rng = Rng::new(21);
    let ctl = Controller::new(params().paper_estimate());
    let p = &ctl.params;
    for _ in 0..100 {
        let (q, v) = (rng.q(), rng.v_dot());
        let m = measure(&q, &v, &params());
        let r = reference(&mut rng, &m);
        let out = ctl.control(&m, &r);
        let (x_star, _) = ctl.x_ddot_star(&m, &r);
        let qh = Q::new(m.x[2], m.x[3], m.phi, m.theta_1, m.theta_2);
        let j1 = diff_drive::j1(&qh, p);
        let paper = j1.transpose()
            * (operational::m_bar(&qh, p).unwrap() * x_star
                + operational::v_bar(&qh, &v, p).unwrap());
        assert!(
            (out.tau - paper).amax() <= 1e-9 * paper.amax().max(1.0),
            "{} vs {paper}",
            out.tau
        );
        assert!(!out.damped);
    }
}

#[test]
fn exact_parameters_impose_the_designed_error_dynamics() {
    // Eq. (25): with the plant's own parameters, x_ddot = x_ddot*, i.e.
    // e_ddot + k_v e_dot + k_p e = 0 at every instant.
    let mut rng = Rng::new(22);
    let p = params();
    let ctl = Controller::new(p);
    for _ in 0..100 {
        let (_, _, m, r, x_ddot) = applied(&mut rng, &ctl, &p);
        let (x_star, e) = ctl.x_ddot_star(&m, &r);
        assert!((x_ddot - x_star).amax() < 1e-9 * x_star.amax().max(1.0));
        let e_ddot = r.x_ddot - x_ddot;
        let e_dot = r.x_dot - m.x_dot;
        let residual = e_ddot + e_dot * ctl.k_v + e * ctl.k_p;
        assert!(residual.amax() < 1e-8, "{residual}");
    }
}

#[test]
fn parameter_errors_leave_exactly_the_disturbance_of_eq_28() {
    let mut rng = Rng::new(23);
    let truth = params();
    let ctl = Controller::new(truth.paper_estimate());
    for _ in 0..100 {
        let (q, v, m, r, x_ddot) = applied(&mut rng, &ctl, &truth);
        let (x_star, _) = ctl.x_ddot_star(&m, &r);
        let d = error_disturbance(&q, &v, &x_star, &truth, &ctl.params).unwrap();
        let observed = x_star - x_ddot;
        assert!(
            (observed - d).amax() <= 1e-8 * d.amax().max(1.0),
            "{observed} vs {d}"
        );
        assert!(d.amax() > 1e-3, "3-5 % errors must disturb");
    }
}

#[test]
fn stays_finite_and_continuous_at_the_arm_singularity() {
    let p = params();
    let ctl = Controller::new(p);
    let mut rng = Rng::new(24);
    let v = rng.v_dot();
    let r_for = |m: &Measurement| Reference {
        x: m.x + V4::repeat(0.01),
        x_dot: m.x_dot,
        x_ddot: V4::repeat(0.5),
    };
    for th2 in [0.0, 1e-300, 1e-12, -1e-8, 1e-3, std::f64::consts::PI] {
        let q = Q::new(1.0, 2.0, 0.3, 0.4, th2);
        let m = measure(&q, &v, &p);
        let out = ctl.control(&m, &r_for(&m));
        assert!(
            out.tau.iter().all(|t| t.is_finite()),
            "theta_2 = {th2}: {}",
            out.tau
        );
        assert!(out.damped);
        assert!((out.det_j_a - diff_drive::det_j_a(th2, &p)).abs() < 1e-18);
    }
    // Across the threshold the damping fades in continuously.
    let th = DAMPING_THRESHOLD.asin();
    let at = |th2: f64| {
        let q = Q::new(1.0, 2.0, 0.3, 0.4, th2);
        let m = measure(&q, &v, &p);
        ctl.control(&m, &r_for(&m))
    };
    let (above, below) = (at(th + 1e-9), at(th - 1e-9));
    assert!(!above.damped && below.damped);
    assert!(
        (above.tau - below.tau).amax() <= 1e-5 * above.tau.amax(),
        "{} vs {}",
        above.tau,
        below.tau
    );
}

#[test]
fn settings_are_validated() {
    assert!(Controller::default().validate().is_ok());
    let bad = [
        Controller {
            k_p: 0.0,
            ..Controller::default()
        },
        Controller {
            k_v: f64::NAN,
            ..Controller::default()
        },
        Controller {
            damping_threshold: 1.0,
            ..Controller::default()
        },
        Controller {
            damping_max: -1.0,
            ..Controller::default()
        },
        Controller::new(Params {
            m_2: -3.5,
            ..params()
        }),
    ];
    for c in bad {
        let e = c.validate().unwrap_err().to_string();
        assert!(
            e.contains("k_p") || e.contains("k_v") || e.contains("damping") || e.contains("m_2"),
            "{e}"
        );
    }
}
