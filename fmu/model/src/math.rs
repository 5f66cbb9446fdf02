//! The transcendental functions of the model, from the pure-Rust `libm` crate (a port of musl's
//! libm) instead of the platform's C library: glibc and the Windows runtime differ by an ulp on
//! some arguments, and with one implementation the linux64 and win64 FMUs compute the same bits,
//! so a regression baseline recorded on one platform holds on the other (issue 10). `sqrt` and
//! the arithmetic are IEEE 754 correctly rounded everywhere and stay as they are.

#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin x, cos x)`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}
