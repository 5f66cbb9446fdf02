//! The regressors of [`mobman_model::identification`] behind a C ABI, for the test-bench's
//! `mobman identify` (through ctypes): the identification's physics stays in the model crate.
//!
//! Every function takes the platform (`1` the differential drive, `2` the car-like platform,
//! the trajectory FMU's codes), reads arrays of `n` samples row by row and writes row by row,
//! and returns a status: [`OK`], [`UNKNOWN_PLATFORM`], [`BAD_PARAMETERS`] (not the platform's
//! count, or a value [`mobman_model::Params::validate`] refuses), [`NOT_FINITE`] (a sample
//! that is NaN or infinite) or [`PANICKED`] (a bug: nothing crosses the C boundary). The
//! parameters are the plant FMU's, in its order; only the geometry shapes the regressors.

use mobman_model::car_dynamics::CarParams;
use mobman_model::identification::{arm_terms, Identifiable};
use mobman_model::Params;
use nalgebra::Vector4;
use std::ffi::{c_char, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;

pub const OK: i32 = 0;
pub const UNKNOWN_PLATFORM: i32 = 1;
pub const BAD_PARAMETERS: i32 = 2;
pub const NOT_FINITE: i32 = 3;
pub const PANICKED: i32 = 4;

/// The platform's parameters from the plant FMU's order, validated.
trait Plant: Identifiable + Sized {
    const COUNT: usize;
    fn from_slice(a: &[f64]) -> Option<Self>;
}

impl Plant for Params {
    const COUNT: usize = 13;
    fn from_slice(a: &[f64]) -> Option<Self> {
        let p = Params::from_array(a.try_into().ok()?);
        p.validate().ok().map(|_| p)
    }
}

impl Plant for CarParams {
    const COUNT: usize = 14;
    fn from_slice(a: &[f64]) -> Option<Self> {
        let p = CarParams::from_array(a.try_into().ok()?);
        p.validate().ok().map(|_| p)
    }
}

/// What a function does with the platform's type, called once with the right one.
trait Job {
    fn run<P: Plant>(self) -> i32;
}

fn dispatch(platform: u32, job: impl Job) -> i32 {
    let run = AssertUnwindSafe(|| match platform {
        1 => job.run::<Params>(),
        2 => job.run::<CarParams>(),
        _ => UNKNOWN_PLATFORM,
    });
    catch_unwind(run).unwrap_or(PANICKED)
}

/// `n` samples of `width` values from `ptr`, or `None` if one is not finite.
///
/// # Safety
/// `ptr` points to `n * width` values.
unsafe fn samples<'a>(ptr: *const f64, n: usize, width: usize) -> Option<&'a [f64]> {
    // SAFETY: the caller's promise.
    let s = unsafe { std::slice::from_raw_parts(ptr, n * width) };
    s.iter().all(|x| x.is_finite()).then_some(s)
}

/// The plant's parameters from `params` (`n_params` values).
///
/// # Safety
/// `params` points to `n_params` values.
unsafe fn plant<P: Plant>(params: *const f64, n_params: usize) -> Option<P> {
    if n_params != P::COUNT {
        return None;
    }
    // SAFETY: the caller's promise.
    P::from_slice(unsafe { std::slice::from_raw_parts(params, n_params) })
}

fn v4(s: &[f64]) -> Vector4<f64> {
    Vector4::from_column_slice(s)
}

/// Writes `columns` (vectors of `rows` entries) row-major into `out` at sample `i`: entry
/// `(row, column)` at `out[(i * rows + row) * columns.len() + column]`.
fn put<const R: usize>(out: &mut [f64], i: usize, columns: &[nalgebra::SVector<f64, R>]) {
    let nc = columns.len();
    for (j, col) in columns.iter().enumerate() {
        for r in 0..R {
            out[(i * R + r) * nc + j] = col[r];
        }
    }
}

/// `sizes[0..4]` = the number of coordinates `q`, of base parameters, of kinematic parameters
/// and of the plant's parameters.
///
/// # Safety
/// `sizes` points to 4 writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn mobman_identify_sizes(platform: u32, sizes: *mut usize) -> i32 {
    struct Sizes(*mut usize);
    impl Job for Sizes {
        fn run<P: Plant>(self) -> i32 {
            let s = [P::Q, P::BASE.len(), P::KINEMATIC.len(), P::COUNT];
            // SAFETY: the caller's promise.
            unsafe { std::slice::from_raw_parts_mut(self.0, 4) }.copy_from_slice(&s);
            OK
        }
    }
    dispatch(platform, Sizes(sizes))
}

/// The base (`which = 0`), kinematic (`which = 1`) or the plant's own (`which = 2`, in its
/// FMU's order) parameters' names, comma-separated, NUL terminated, static; null for an unknown
/// platform or `which`.
#[unsafe(no_mangle)]
pub extern "C" fn mobman_identify_names(platform: u32, which: u32) -> *const c_char {
    static NAMES: OnceLock<[CString; 6]> = OnceLock::new();
    let names = NAMES.get_or_init(|| {
        let joined = |n: &[&str]| CString::new(n.join(",")).unwrap_or_default();
        [
            joined(Params::BASE),
            joined(Params::KINEMATIC),
            joined(&Params::NAMES),
            joined(CarParams::BASE),
            joined(CarParams::KINEMATIC),
            joined(&CarParams::NAMES),
        ]
    });
    match (platform, which) {
        (1 | 2, 0..=2) => names[3 * (platform as usize - 1) + which as usize].as_ptr(),
        _ => std::ptr::null(),
    }
}

/// The base and kinematic parameters of the plant's parameters `params`.
///
/// # Safety
/// `params` points to `n_params` values; `base` and `kinematic` to as many writable values as
/// [`mobman_identify_sizes`] gives.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn mobman_identify_base(
    platform: u32,
    params: *const f64,
    n_params: usize,
    base: *mut f64,
    kinematic: *mut f64,
) -> i32 {
    struct Base(*const f64, usize, *mut f64, *mut f64);
    impl Job for Base {
        fn run<P: Plant>(self) -> i32 {
            // SAFETY: the caller's promises.
            let Some(p) = (unsafe { plant::<P>(self.0, self.1) }) else {
                return BAD_PARAMETERS;
            };
            let (b, k) = (p.base(), p.kinematic());
            unsafe {
                std::slice::from_raw_parts_mut(self.2, b.len()).copy_from_slice(&b);
                std::slice::from_raw_parts_mut(self.3, k.len()).copy_from_slice(&k);
            }
            OK
        }
    }
    dispatch(platform, Base(params, n_params, base, kinematic))
}

/// The acceleration form `Y(q, v, v_dot)` at `n` samples: `y` gets `n x 4 x n_base` values
/// (sample, equation, base parameter), `Y pi = M* v_dot + V*`.
///
/// # Safety
/// `params` points to `n_params` values, `q` to `n x n_q`, `v` and `v_dot` to `n x 4`, `y` to
/// `n x 4 x n_base` writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn mobman_identify_regressor(
    platform: u32,
    params: *const f64,
    n_params: usize,
    n: usize,
    q: *const f64,
    v: *const f64,
    v_dot: *const f64,
    y: *mut f64,
) -> i32 {
    struct Regressor([*const f64; 4], usize, usize, *mut f64);
    impl Job for Regressor {
        fn run<P: Plant>(self) -> i32 {
            let ([params, q, v, a], n_params, n) = (self.0, self.1, self.2);
            // SAFETY: the caller's promises.
            let Some(p) = (unsafe { plant::<P>(params, n_params) }) else {
                return BAD_PARAMETERS;
            };
            let inputs = unsafe { (samples(q, n, P::Q), samples(v, n, 4), samples(a, n, 4)) };
            let (Some(q), Some(v), Some(a)) = inputs else {
                return NOT_FINITE;
            };
            let out = unsafe { std::slice::from_raw_parts_mut(self.3, n * 4 * P::BASE.len()) };
            for i in 0..n {
                let (qi, vi, ai) = (&q[i * P::Q..][..P::Q], &v[i * 4..][..4], &a[i * 4..][..4]);
                put(out, i, &p.regressor(qi, &v4(vi), &v4(ai)));
            }
            OK
        }
    }
    dispatch(platform, Regressor([params, q, v, v_dot], n_params, n, y))
}

/// The momentum form at `n` samples: `momentum` gets the columns of `M* v`, `rest` those of
/// `W = V* - M*_dot v`, each `n x 4 x n_base` values, so that `d/dt (M* v) + W = tau`.
///
/// # Safety
/// `params` points to `n_params` values, `q` to `n x n_q`, `v` to `n x 4`, `momentum` and
/// `rest` to `n x 4 x n_base` writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn mobman_identify_momentum(
    platform: u32,
    params: *const f64,
    n_params: usize,
    n: usize,
    q: *const f64,
    v: *const f64,
    momentum: *mut f64,
    rest: *mut f64,
) -> i32 {
    struct Momentum([*const f64; 3], usize, usize, [*mut f64; 2]);
    impl Job for Momentum {
        fn run<P: Plant>(self) -> i32 {
            let ([params, q, v], n_params, n, [po, wo]) = (self.0, self.1, self.2, self.3);
            // SAFETY: the caller's promises.
            let Some(p) = (unsafe { plant::<P>(params, n_params) }) else {
                return BAD_PARAMETERS;
            };
            let (Some(q), Some(v)) = (unsafe { (samples(q, n, P::Q), samples(v, n, 4)) }) else {
                return NOT_FINITE;
            };
            let size = n * 4 * P::BASE.len();
            let (po, wo) = unsafe {
                (
                    std::slice::from_raw_parts_mut(po, size),
                    std::slice::from_raw_parts_mut(wo, size),
                )
            };
            for i in 0..n {
                let (pj, wj) = p.momentum(&q[i * P::Q..][..P::Q], &v4(&v[i * 4..][..4]));
                put(po, i, &pj);
                put(wo, i, &wj);
            }
            OK
        }
    }
    dispatch(
        platform,
        Momentum([params, q, v], n_params, n, [momentum, rest]),
    )
}

/// The kinematics at `n` samples: `rates` gets the columns of `(x_F_dot, y_F_dot, phi_dot)`
/// per kinematic parameter (`n x 3 x n_kinematic`), `arm` those of `E - F` per `l_1` and `l_2`
/// (`n x 2 x 2`).
///
/// # Safety
/// `q` points to `n x n_q` values, `v` to `n x 4`, `rates` to `n x 3 x n_kinematic` and `arm`
/// to `n x 4` writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn mobman_identify_kinematics(
    platform: u32,
    n: usize,
    q: *const f64,
    v: *const f64,
    rates: *mut f64,
    arm: *mut f64,
) -> i32 {
    struct Kinematics([*const f64; 2], usize, [*mut f64; 2]);
    impl Job for Kinematics {
        fn run<P: Plant>(self) -> i32 {
            let ([q, v], n, [ro, ao]) = (self.0, self.1, self.2);
            // SAFETY: the caller's promises.
            let (Some(q), Some(v)) = (unsafe { (samples(q, n, P::Q), samples(v, n, 4)) }) else {
                return NOT_FINITE;
            };
            let (ro, ao) = unsafe {
                (
                    std::slice::from_raw_parts_mut(ro, n * 3 * P::KINEMATIC.len()),
                    std::slice::from_raw_parts_mut(ao, n * 4),
                )
            };
            // The links' angles are the last two coordinates on both platforms.
            for i in 0..n {
                let qi = &q[i * P::Q..][..P::Q];
                put(ro, i, &P::rate_terms(qi, &v4(&v[i * 4..][..4])));
                put(ao, i, &arm_terms(qi[2], qi[P::Q - 2], qi[P::Q - 1]));
            }
            OK
        }
    }
    dispatch(platform, Kinematics([q, v], n, [rates, arm]))
}
