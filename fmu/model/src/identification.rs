//! The reduced dynamics and the kinematics in linear-in-parameters form, for identifying the
//! parameters from a logged motion (robot identification's base parameters).
//!
//! Once the geometry that shapes the bodies' velocity maps is fixed (`r`, `b`, `l_G`, `l_1` for
//! the differential drive; `r`, `l`, `l_1` for the car), `M*` and `V*` are linear in a few
//! combinations `pi` of the masses, the centres of mass and the inertias: each body, whose
//! centre lies a distance `d` from a reference point of known motion along a direction of known
//! angle, contributes through `m`, its first moment `m d` and its inertia about the reference
//! point `J + m d^2`. So
//!
//! `M*(q) v_dot + V*(q, v) = Y(q, v, v_dot) pi`, with `Y` the sum of each parameter's terms,
//!
//! built here from the same body kinematics as [`dynamics::m_star_v_star`] and
//! [`car_dynamics::m_star_v_star`] (their `frame`s). The momentum form needs no acceleration:
//! `d/dt (M* v) + W(q, v) = tau` with `W = V* - M*_dot v`, each linear in `pi`
//! ([`Identifiable::momentum`]; `M*_dot` by automatic differentiation along `q_dot = S(q) v`).
//! The kinematics are linear in their own combinations `kappa`: the platform's rates
//! `(x_F_dot, y_F_dot, phi_dot) = sum_j kappa_j K_j(q, v)` and the arm's reach
//! `E - F = l_1 u(phi + theta_1) + l_2 u(phi + theta_1 + theta_2)`.

use crate::car_dynamics::{self, car_frame, CarFrame, CarParams};
use crate::dynamics::{self, frame, Frame};
use crate::math::{c, sin_cos, Dual, Real};
use crate::Params;
use nalgebra::{DVector, Matrix2x4, Matrix4, RowVector4, Vector2, Vector3, Vector4};

/// One base parameter's share of `M*` and `V*`: its value times these is its contribution.
pub type Terms<T> = (Matrix4<T>, Vector4<T>);

/// A platform whose dynamics and kinematics are written in base parameters.
pub trait Identifiable {
    /// Number of generalized coordinates `q`.
    const Q: usize;
    /// The base parameters' names (spec names and their products), in the order of
    /// [`Identifiable::terms`].
    const BASE: &'static [&'static str];
    /// The kinematic parameters' names, in the order of [`Identifiable::rate_terms`].
    const KINEMATIC: &'static [&'static str];

    /// Each base parameter's terms at `(q, v)` (only the geometry of `self` is used).
    fn terms<T: Real>(&self, q: &[T], v: &Vector4<T>) -> Vec<Terms<T>>;

    /// The base parameters of the physical parameters `self`.
    fn base(&self) -> Vec<f64>;

    /// `q_dot = S(q) v`.
    fn q_dot(&self, q: &[f64], v: &Vector4<f64>) -> Vec<f64>;

    /// The platform's rates `(x_F_dot, y_F_dot, phi_dot)` per unit of each kinematic parameter.
    fn rate_terms(q: &[f64], v: &Vector4<f64>) -> Vec<Vector3<f64>>;

    /// The kinematic parameters of the physical parameters `self`.
    fn kinematic(&self) -> Vec<f64>;

    /// The acceleration form `Y(q, v, v_dot)`: column `j` is `M*_j v_dot + V*_j`.
    fn regressor(&self, q: &[f64], v: &Vector4<f64>, v_dot: &Vector4<f64>) -> Vec<Vector4<f64>> {
        let t = self.terms(q, v);
        t.iter().map(|(m, w)| m * v_dot + w).collect()
    }

    /// The momentum form: columns `M*_j v` (the momentum) and `V*_j - M*_j_dot v` (`W`).
    fn momentum(&self, q: &[f64], v: &Vector4<f64>) -> (Vec<Vector4<f64>>, Vec<Vector4<f64>>) {
        let q_dot = self.q_dot(q, v);
        let qd: Vec<Dual> = q
            .iter()
            .zip(&q_dot)
            .map(|(&x, &d)| Dual::new(x, d))
            .collect();
        let vd = v.map(Dual::from);
        let t = self.terms(&qd, &vd);
        let p = t.iter().map(|(m, _)| m.map(|x| x.re) * v).collect();
        let w = t
            .iter()
            .map(|(m, w)| w.map(|x| x.re) - m.map(|x| x.eps) * v)
            .collect();
        (p, w)
    }
}

/// The arm's reach `E - F` per unit of `l_1` and of `l_2` (any platform: `phi`, `theta_1`,
/// `theta_2` are given).
pub fn arm_terms(phi: f64, theta_1: f64, theta_2: f64) -> [Vector2<f64>; 2] {
    [unit(phi + theta_1), unit(phi + theta_1 + theta_2)]
}

fn unit<T: Real>(a: T) -> Vector2<T> {
    let (s, co) = sin_cos(a);
    Vector2::new(co, s)
}

/// A link's own kinematics: its unit vector `u`, normal `n`, rate row `a` and absolute rate
/// `w = a v`.
struct Link<T: Real> {
    u: Vector2<T>,
    n: Vector2<T>,
    a: RowVector4<T>,
    w: T,
}

/// A body whose centre of mass lies `d` along its link's `u` from a reference point of
/// velocity map `x` and acceleration `c` (at `v_dot = 0`; `alpha = a_dot v` likewise): its
/// terms per unit of `m`, of `m d` and of `J + m d^2`.
struct Body<T: Real> {
    x: Matrix2x4<T>,
    c: Vector2<T>,
    link: Link<T>,
    alpha: T,
}

impl<T: Real> Body<T> {
    fn terms(&self) -> [Terms<T>; 3] {
        let Link { u, n, a, w } = self.link;
        let na = n * a;
        let turn = n * self.alpha - u * (w * w);
        [
            (self.x.transpose() * self.x, self.x.transpose() * self.c),
            (
                self.x.transpose() * na + na.transpose() * self.x,
                self.x.transpose() * turn + na.transpose() * self.c,
            ),
            (a.transpose() * a, a.transpose() * self.alpha),
        ]
    }

    /// The next body, on `link`, from this one's far joint `l` along `u`.
    fn next(&self, l: T, link: Link<T>) -> Body<T> {
        let Link { u, n, a, w } = self.link;
        Body {
            x: self.x + n * a * l,
            c: self.c + (n * self.alpha - u * (w * w)) * l,
            link,
            alpha: self.alpha,
        }
    }
}

impl Identifiable for Params {
    const Q: usize = 5;
    const BASE: &'static [&'static str] = &[
        "m_0",
        "J_0",
        "m_1",
        "m_1*l_c1",
        "J_1+m_1*l_c1^2",
        "m_2",
        "m_2*l_c2",
        "J_2+m_2*l_c2^2",
    ];
    const KINEMATIC: &'static [&'static str] = &["r/2", "l_G*r/b", "r/b"];

    fn terms<T: Real>(&self, q: &[T], v: &Vector4<T>) -> Vec<Terms<T>> {
        let q = nalgebra::SVector::<T, 5>::from_column_slice(q);
        let Frame {
            a,
            x_g,
            x_f,
            c_g,
            c_f,
            u,
            n,
            w,
        } = frame(&q, v, self);
        let z = T::zero();
        // The platform turns about G, its centre of mass: m_0 and J_0 alone.
        let platform = (x_g.transpose() * x_g, x_g.transpose() * c_g);
        let turning = (a[0].transpose() * a[0], Vector4::zeros());
        let link = |i: usize| Link {
            u: u[i],
            n: n[i],
            a: a[i + 1],
            w: w[i],
        };
        let upper = Body {
            x: x_f,
            c: c_f,
            link: link(0),
            alpha: z,
        };
        let forearm = upper.next(c(self.l_1), link(1));
        let mut out = vec![platform, turning];
        out.extend(upper.terms());
        out.extend(forearm.terms());
        out
    }

    fn base(&self) -> Vec<f64> {
        let mut out = vec![self.m_0, self.J_0];
        out.extend(triple(self.m_1, self.l_c1, self.J_1));
        out.extend(triple(self.m_2, self.l_c2, self.J_2));
        out
    }

    fn q_dot(&self, q: &[f64], v: &Vector4<f64>) -> Vec<f64> {
        let q = crate::Q::from_column_slice(q);
        (dynamics::s_matrix(&q, self) * v).as_slice().to_vec()
    }

    fn rate_terms(q: &[f64], v: &Vector4<f64>) -> Vec<Vector3<f64>> {
        // Eq. (2): G rolls at r/2 (theta_l_dot + theta_r_dot) along the heading, the platform
        // turns at r/b (theta_r_dot - theta_l_dot), and F sits l_G ahead of G.
        let (s, co) = sin_cos(q[2]);
        let (sum, diff) = (v[0] + v[1], v[0] - v[1]);
        vec![
            Vector3::new(co * sum, s * sum, 0.0),
            Vector3::new(s * diff, -co * diff, 0.0),
            Vector3::new(0.0, 0.0, -diff),
        ]
    }

    fn kinematic(&self) -> Vec<f64> {
        vec![self.r / 2.0, self.l_g * self.r / self.b, self.r / self.b]
    }
}

/// `[m, m d, J + m d^2]`.
fn triple(m: f64, d: f64, j: f64) -> [f64; 3] {
    [m, m * d, j + m * d * d]
}

impl Identifiable for CarParams {
    const Q: usize = 6;
    const BASE: &'static [&'static str] = &[
        "m_0",
        "m_0*l_G",
        "J_0+m_0*l_G^2",
        "m_1",
        "m_1*l_c1",
        "J_1+m_1*l_c1^2",
        "m_2",
        "m_2*l_c2",
        "J_2+m_2*l_c2^2",
        "J_s",
    ];
    const KINEMATIC: &'static [&'static str] = &["r", "r/l"];

    fn terms<T: Real>(&self, q: &[T], v: &Vector4<T>) -> Vec<Terms<T>> {
        let q = nalgebra::SVector::<T, 6>::from_column_slice(q);
        let CarFrame {
            a,
            x_f,
            c_f,
            u,
            n,
            w,
            phi_ddot,
        } = car_frame(&q, v, self);
        // The platform's centre G lies l_G behind F: d = -l_G, so its first moment's terms
        // change sign to be those of m_0 l_G.
        let link = |i: usize| Link {
            u: u[i],
            n: n[i],
            a: a[i],
            w: w[i],
        };
        let body = |i| Body {
            x: x_f,
            c: c_f,
            link: link(i),
            alpha: phi_ddot,
        };
        let platform = body(0);
        let [m_0, first, j_0] = platform.terms();
        let first = (-first.0, -first.1);
        let upper = body(1);
        let forearm = upper.next(c(self.base.l_1), link(2));
        let fork = (a[3].transpose() * a[3], a[3].transpose() * phi_ddot);
        let mut out = vec![m_0, first, j_0];
        out.extend(upper.terms());
        out.extend(forearm.terms());
        out.push(fork);
        out
    }

    fn base(&self) -> Vec<f64> {
        let b = &self.base;
        let mut out = triple(b.m_0, b.l_g, b.J_0).to_vec();
        out.extend(triple(b.m_1, b.l_c1, b.J_1));
        out.extend(triple(b.m_2, b.l_c2, b.J_2));
        out.push(self.J_s);
        out
    }

    fn q_dot(&self, q: &[f64], v: &Vector4<f64>) -> Vec<f64> {
        let q = car_dynamics::Q6::from_column_slice(q);
        (car_dynamics::s_matrix(&q, self) * v).as_slice().to_vec()
    }

    fn rate_terms(q: &[f64], v: &Vector4<f64>) -> Vec<Vector3<f64>> {
        // Eq. (8): F rolls at r omega along beta = phi + gamma; the platform turns at
        // r omega sin(gamma) / l.
        let (sb, cb) = sin_cos(q[2] + q[3]);
        let omega = v[0];
        vec![
            Vector3::new(cb * omega, sb * omega, 0.0),
            Vector3::new(0.0, 0.0, crate::math::sin(q[3]) * omega),
        ]
    }

    fn kinematic(&self) -> Vec<f64> {
        vec![self.base.r, self.base.r / self.l]
    }
}

/// `sum_j pi_j terms_j`: what [`Identifiable::terms`] add up to (`M*` and `V*`).
pub fn assemble(terms: &[Terms<f64>], pi: &[f64]) -> (Matrix4<f64>, Vector4<f64>) {
    let pi = DVector::from_column_slice(pi);
    terms.iter().zip(pi.iter()).fold(
        (Matrix4::zeros(), Vector4::zeros()),
        |(m, v), ((mj, vj), &p)| (m + mj * p, v + vj * p),
    )
}
