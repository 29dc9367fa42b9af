//! Forward-mode dual numbers: a value and its gradient with respect to `N` seed variables,
//! carried through every operation by the chain rule. Over `f64` they give exact Jacobians (to
//! round-off); over [`super::Interval`] they enclose the Jacobian over a box.

use std::ops::{Add, Div, Mul, Neg, Sub};

use super::Real;

/// `v + Σ d_k·ε_k`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual<T, const N: usize> {
    /// Value.
    pub v: T,
    /// Gradient with respect to the seeds.
    pub d: [T; N],
}

impl<T: Real, const N: usize> Dual<T, N> {
    /// A constant (zero gradient).
    #[inline]
    pub fn constant(v: T) -> Self {
        Self {
            v,
            d: [T::cst(0.0); N],
        }
    }

    /// The seed variable `k` with value `v` (gradient e_k).
    #[inline]
    pub fn variable(v: T, k: usize) -> Self {
        let mut d = [T::cst(0.0); N];
        d[k] = T::cst(1.0);
        Self { v, d }
    }

    #[inline]
    fn map_d(self, f: impl Fn(T) -> T) -> [T; N] {
        let mut d = self.d;
        d.iter_mut().for_each(|x| *x = f(*x));
        d
    }
}

impl<T: Real, const N: usize> Add for Dual<T, N> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        let mut d = self.d;
        for (a, b) in d.iter_mut().zip(o.d) {
            *a = *a + b;
        }
        Self { v: self.v + o.v, d }
    }
}

impl<T: Real, const N: usize> Sub for Dual<T, N> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        let mut d = self.d;
        for (a, b) in d.iter_mut().zip(o.d) {
            *a = *a - b;
        }
        Self { v: self.v - o.v, d }
    }
}

impl<T: Real, const N: usize> Neg for Dual<T, N> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self {
            v: -self.v,
            d: self.map_d(|x| -x),
        }
    }
}

impl<T: Real, const N: usize> Mul for Dual<T, N> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let mut d = self.d;
        for (a, b) in d.iter_mut().zip(o.d) {
            *a = *a * o.v + self.v * b;
        }
        Self { v: self.v * o.v, d }
    }
}

impl<T: Real, const N: usize> Div for Dual<T, N> {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let q = self.v / o.v;
        let mut d = self.d;
        for (a, b) in d.iter_mut().zip(o.d) {
            *a = (*a - q * b) / o.v;
        }
        Self { v: q, d }
    }
}

impl<T: Real, const N: usize> Real for Dual<T, N> {
    #[inline]
    fn cst(v: f64) -> Self {
        Self::constant(T::cst(v))
    }
    #[inline]
    fn sin(self) -> Self {
        let c = self.v.cos();
        Self {
            v: self.v.sin(),
            d: self.map_d(|x| x * c),
        }
    }
    #[inline]
    fn cos(self) -> Self {
        let s = self.v.sin();
        Self {
            v: self.v.cos(),
            d: self.map_d(|x| -(x * s)),
        }
    }
    #[inline]
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        let half_inv = T::cst(0.5) / r;
        Self {
            v: r,
            d: self.map_d(|x| x * half_inv),
        }
    }
    #[inline]
    fn sqr(self) -> Self {
        let two_v = self.v.scale(2.0);
        Self {
            v: self.v.sqr(),
            d: self.map_d(|x| x * two_v),
        }
    }
    #[inline]
    fn scale(self, k: f64) -> Self {
        Self {
            v: self.v.scale(k),
            d: self.map_d(|x| x.scale(k)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::Interval;
    use super::*;

    fn f<T: Real>(x: T, y: T) -> T {
        (x.sin() * y + x.cos().sqr()) / (y.sqr() + T::cst(1.0)).sqrt()
    }

    #[test]
    fn gradients_match_central_differences_and_interval_duals_enclose_them() {
        let (x, y) = (0.7, -1.3);
        let d = f(Dual::<f64, 2>::variable(x, 0), Dual::variable(y, 1));
        let h = 1e-6;
        let fx = (f(x + h, y) - f(x - h, y)) / (2.0 * h);
        let fy = (f(x, y + h) - f(x, y - h)) / (2.0 * h);
        assert!((d.v - f(x, y)).abs() < 1e-15);
        assert!((d.d[0] - fx).abs() < 1e-8 && (d.d[1] - fy).abs() < 1e-8);
        // Over a box, the interval dual encloses the gradient at every sample point.
        let (bx, by) = (Interval::new(0.5, 0.9), Interval::new(-1.5, -1.1));
        let e = f(Dual::<Interval, 2>::variable(bx, 0), Dual::variable(by, 1));
        for i in 0..=10 {
            for j in 0..=10 {
                let (px, py) = (0.5 + 0.04 * i as f64, -1.5 + 0.04 * j as f64);
                let g = f(Dual::<f64, 2>::variable(px, 0), Dual::variable(py, 1));
                assert!(e.v.contains(g.v) && e.d[0].contains(g.d[0]) && e.d[1].contains(g.d[1]));
            }
        }
    }
}
