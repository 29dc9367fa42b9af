//! Elementary functions computed by the same Rust code on every platform.
//!
//! `f64::sin`, `exp`, `powf`, `atan2`, `hypot`… call the platform's C library, which rounds them
//! differently in the last place on linux64 (glibc) and win64 (mingw-w64's CRT); an FMU's two
//! binaries would then compute different trajectories from the same state. These call the
//! `libm` crate (a Rust port of musl's libm, errors below 1 ulp) instead, so the FMUs, the
//! studies and the design compute the same bits on both. `crates/models/clippy.toml` refuses the
//! std versions in this crate. What remains platform-dependent: nothing in the models; nalgebra's
//! matrix exponential (the controller's zero-order hold) calls `powf`/`log2` only to choose its
//! Padé degree and scaling, and scales by exact powers of two.

use std::borrow::Borrow;

use nalgebra::Complex;

/// sin x.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// tan x.
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

/// eˣ.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// eˣ − 1, accurate near 0.
#[inline]
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

/// ln x.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// ln(1 + x), accurate near 0.
#[inline]
pub fn ln_1p(x: f64) -> f64 {
    libm::log1p(x)
}

/// log₁₀ x.
#[inline]
pub fn log10(x: f64) -> f64 {
    libm::log10(x)
}

/// xʸ.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// atan x.
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// The angle of (x, y) from the x axis, in (−π, π].
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// √(x² + y²) without overflow.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// |z|.
#[inline]
pub fn abs(z: impl Borrow<Complex<f64>>) -> f64 {
    let z = z.borrow();
    hypot(z.re, z.im)
}

/// arg z, in (−π, π].
#[inline]
pub fn arg(z: impl Borrow<Complex<f64>>) -> f64 {
    let z = z.borrow();
    atan2(z.im, z.re)
}

/// r·e^{jθ}.
#[inline]
pub fn polar(r: f64, theta: f64) -> Complex<f64> {
    Complex::new(r * cos(theta), r * sin(theta))
}

/// The principal natural logarithm of z.
#[inline]
pub fn complex_ln(z: impl Borrow<Complex<f64>>) -> Complex<f64> {
    let z = z.borrow();
    Complex::new(ln(abs(z)), arg(z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::disallowed_methods)] // the platform's versions, to compare with
    fn agree_with_the_platform_to_an_ulp_or_two() {
        // Not bit for bit (that is the point), but the same functions.
        for x in [-7.3, -1.0, -1e-9, 0.0, 0.3, 1.0, 2.5, 100.0] {
            let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1e-300);
            assert!(close(sin(x), x.sin()), "sin {x}");
            assert!(close(cos(x), x.cos()), "cos {x}");
            assert!(close(exp(x), x.exp()), "exp {x}");
            assert!(close(atan2(x, 0.7), x.atan2(0.7)), "atan2 {x}");
            assert!(close(hypot(x, 3.0), x.hypot(3.0)), "hypot {x}");
            if x > 0.0 {
                assert!(close(ln(x), x.ln()), "ln {x}");
                assert!(close(powf(x, 1.7), x.powf(1.7)), "powf {x}");
            }
        }
        let z = polar(2.0, 0.5);
        assert!((abs(z) - 2.0).abs() < 1e-15 && (arg(z) - 0.5).abs() < 1e-15);
        let l = complex_ln(z);
        assert!((l.re - 2f64.ln()).abs() < 1e-15 && (l.im - 0.5).abs() < 1e-15);
    }
}
