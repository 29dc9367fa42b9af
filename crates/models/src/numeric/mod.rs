//! Numbers the models can be evaluated in besides `f64`, physics- and FMI-free:
//!
//! - [`interval`]: closed intervals with outward rounding, so that an expression evaluated on
//!   intervals encloses every value it takes on them (the certified bounds of the design);
//! - [`dual`]: forward-mode dual numbers (value and gradient), over `f64` or over intervals, for
//!   exact Jacobians and their enclosures over a box;
//! - [`Real`]: the arithmetic a model needs, implemented by all three, so that one generic model
//!   function serves plain evaluation, Jacobians and enclosures;
//! - [`Cx`]: complex numbers over any [`Real`] (the network phasors of the models);
//! - [`search`]: the one bisection and the one golden-section search of the project.

pub mod dual;
pub mod interval;
pub mod lti;
pub mod math;
pub mod search;

use std::ops::{Add, Div, Mul, Neg, Sub};

pub use dual::Dual;
pub use interval::Interval;

/// The arithmetic a model is written in: field operations, `sin`, `cos`, `sqrt`, constants.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A constant of the model (taken as exact).
    fn cst(v: f64) -> Self;
    /// sin.
    fn sin(self) -> Self;
    /// cos.
    fn cos(self) -> Self;
    /// Square root (of a quantity that is mathematically ≥ 0).
    fn sqrt(self) -> Self;
    /// x² (for intervals tighter than x·x, which does not know both factors are the same).
    fn sqr(self) -> Self;
    /// x·k for a constant k.
    #[inline]
    fn scale(self, k: f64) -> Self {
        self * Self::cst(k)
    }
}

impl Real for f64 {
    #[inline]
    fn cst(v: f64) -> Self {
        v
    }
    #[inline]
    fn sin(self) -> Self {
        math::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        math::cos(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline]
    fn sqr(self) -> Self {
        self * self
    }
    #[inline]
    fn scale(self, k: f64) -> Self {
        self * k
    }
}

/// A complex number over a [`Real`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cx<T> {
    /// Real part.
    pub re: T,
    /// Imaginary part.
    pub im: T,
}

impl<T: Real> Cx<T> {
    /// `re + j·im`.
    #[inline]
    pub fn new(re: T, im: T) -> Self {
        Self { re, im }
    }

    /// A constant.
    #[inline]
    pub fn cst(c: nalgebra::Complex<f64>) -> Self {
        Self::new(T::cst(c.re), T::cst(c.im))
    }

    /// `r·e^{jθ}`.
    #[inline]
    pub fn from_polar(r: T, theta: T) -> Self {
        Self::new(r * theta.cos(), r * theta.sin())
    }

    /// `self·c` for a constant c.
    #[inline]
    pub fn scale(self, c: nalgebra::Complex<f64>) -> Self {
        Self::new(
            self.re.scale(c.re) - self.im.scale(c.im),
            self.re.scale(c.im) + self.im.scale(c.re),
        )
    }

    /// |z|.
    #[inline]
    pub fn norm(self) -> T {
        (self.re.sqr() + self.im.sqr()).sqrt()
    }
}

impl<T: Real> Add for Cx<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
}

impl<T: Real> Sub for Cx<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
}

impl<T: Real> Mul for Cx<T> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}
