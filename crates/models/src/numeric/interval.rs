//! Closed intervals `[lo, hi]` with outward rounding.
//!
//! Each operation computes its ends in round-to-nearest and then moves them one ulp outwards
//! (`next_down`/`next_up`): for `+ − × ÷` and `sqrt`, which IEEE 754 rounds correctly (error
//! ≤ ½ ulp), the result then encloses the exact one. `sin` and `cos` come from the platform's libm,
//! whose error is below 1 ulp on the targets we build for (glibc's published bound for double
//! `sin`/`cos` is 1 ulp); their ends are moved two ulps outwards and clamped to [−1, 1]. A
//! division by an interval that contains 0 gives the whole line, so a bound that cannot be had
//! comes out infinite, never wrong. (Moore, Kearfott and Cloud, *Introduction to Interval
//! Analysis*, SIAM 2009, ch. 2–5, for the operations and the enclosure property.)

use crate::numeric::math;
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::ops::{Add, Div, Mul, Neg, Sub};

use super::Real;

/// A closed interval of reals (`lo ≤ hi`; the ends may be infinite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    lo: f64,
    hi: f64,
}

impl Interval {
    /// `[lo, hi]`; ends in the wrong order are swapped, a NaN end makes the whole line.
    #[inline]
    pub fn new(lo: f64, hi: f64) -> Self {
        if lo.is_nan() || hi.is_nan() {
            return Self::entire();
        }
        Self {
            lo: lo.min(hi),
            hi: lo.max(hi),
        }
    }

    /// The degenerate interval `[v, v]`.
    #[inline]
    pub fn point(v: f64) -> Self {
        Self::new(v, v)
    }

    /// `[c − r, c + r]`, widened so that it holds the exact ends.
    #[inline]
    pub fn around(c: f64, r: f64) -> Self {
        Self::new(c - r, c + r).widened()
    }

    /// `(−∞, ∞)`.
    #[inline]
    pub fn entire() -> Self {
        Self {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
        }
    }

    /// Lower end.
    #[inline]
    pub fn lo(self) -> f64 {
        self.lo
    }

    /// Upper end.
    #[inline]
    pub fn hi(self) -> f64 {
        self.hi
    }

    /// Midpoint.
    #[inline]
    pub fn mid(self) -> f64 {
        0.5 * self.lo + 0.5 * self.hi
    }

    /// Width `hi − lo`.
    #[inline]
    pub fn width(self) -> f64 {
        self.hi - self.lo
    }

    /// Magnitude: the largest |x| in the interval.
    #[inline]
    pub fn mag(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }

    /// Mignitude: the least |x| in the interval (0 if it holds 0).
    #[inline]
    pub fn mig(self) -> f64 {
        if self.lo > 0.0 {
            self.lo
        } else if self.hi < 0.0 {
            -self.hi
        } else {
            0.0
        }
    }

    /// Whether `v` lies in the interval.
    #[inline]
    pub fn contains(self, v: f64) -> bool {
        self.lo <= v && v <= self.hi
    }

    /// The smallest interval holding both.
    #[inline]
    pub fn hull(self, o: Self) -> Self {
        Self {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// The intersection of two enclosures of the same quantity (both hold it, so it is not
    /// empty in exact arithmetic; if rounding made it so, the hull is returned).
    #[inline]
    pub fn intersect(self, o: Self) -> Self {
        let (lo, hi) = (self.lo.max(o.lo), self.hi.min(o.hi));
        if lo <= hi {
            Self { lo, hi }
        } else {
            self.hull(o)
        }
    }

    /// The interval moved one ulp outwards at each end.
    #[inline]
    fn widened(self) -> Self {
        Self {
            lo: self.lo.next_down(),
            hi: self.hi.next_up(),
        }
    }

    /// From two candidate ends computed in round-to-nearest, widened.
    #[inline]
    fn from_ends(a: f64, b: f64) -> Self {
        Self::new(a, b).widened()
    }
}

/// Product of two ends, with 0·∞ = 0 (the convention that keeps products of intervals holding 0
/// and an infinite end enclosing).
#[inline]
fn end_mul(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 { 0.0 } else { a * b }
}

impl Add for Interval {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::from_ends(self.lo + o.lo, self.hi + o.hi)
    }
}

impl Sub for Interval {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::from_ends(self.lo - o.hi, self.hi - o.lo)
    }
}

impl Neg for Interval {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Mul for Interval {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        // A product with an exact zero is exact (and stays 0, not a denormal after widening).
        let zero = Self::point(0.0);
        if self == zero || o == zero {
            return zero;
        }
        let p = [
            end_mul(self.lo, o.lo),
            end_mul(self.lo, o.hi),
            end_mul(self.hi, o.lo),
            end_mul(self.hi, o.hi),
        ];
        let lo = p.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Self::from_ends(lo, hi)
    }
}

impl Div for Interval {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        if o.contains(0.0) {
            return Self::entire();
        }
        let p = [
            self.lo / o.lo,
            self.lo / o.hi,
            self.hi / o.lo,
            self.hi / o.hi,
        ];
        let lo = p.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Self::from_ends(lo, hi)
    }
}

/// `[f(a), f(b)]` of a libm function, two ulps outwards and clamped to [−1, 1].
#[inline]
fn trig_ends(a: f64, b: f64) -> (f64, f64) {
    let lo = a.min(b).next_down().next_down().max(-1.0);
    let hi = a.max(b).next_up().next_up().min(1.0);
    (lo, hi)
}

/// Whether `c + 2kπ` lies in `[lo, hi]` for some integer k (tested with a margin of a few ulps of
/// the ends, so that a critical point at an end is never missed: a wider result is still an
/// enclosure).
#[inline]
fn holds_critical(lo: f64, hi: f64, c: f64) -> bool {
    let margin = 8.0 * f64::EPSILON * lo.abs().max(hi.abs()).max(1.0);
    let k = ((lo - margin - c) / TAU).ceil();
    c + k * TAU <= hi + margin
}

impl Real for Interval {
    #[inline]
    fn cst(v: f64) -> Self {
        Self::point(v)
    }

    #[inline]
    fn sin(self) -> Self {
        if self.width().is_nan() || self.width() >= TAU {
            return Self::new(-1.0, 1.0);
        }
        let (mut lo, mut hi) = trig_ends(math::sin(self.lo), math::sin(self.hi));
        if holds_critical(self.lo, self.hi, FRAC_PI_2) {
            hi = 1.0;
        }
        if holds_critical(self.lo, self.hi, -FRAC_PI_2) {
            lo = -1.0;
        }
        Self { lo, hi }
    }

    #[inline]
    fn cos(self) -> Self {
        if self.width().is_nan() || self.width() >= TAU {
            return Self::new(-1.0, 1.0);
        }
        let (mut lo, mut hi) = trig_ends(math::cos(self.lo), math::cos(self.hi));
        if holds_critical(self.lo, self.hi, 0.0) {
            hi = 1.0;
        }
        if holds_critical(self.lo, self.hi, PI) {
            lo = -1.0;
        }
        Self { lo, hi }
    }

    #[inline]
    fn sqrt(self) -> Self {
        // The quantity is ≥ 0 in exact arithmetic; a negative lower end is overestimation.
        let lo = self.lo.max(0.0).sqrt().next_down().max(0.0);
        let hi = self.hi.max(0.0).sqrt().next_up();
        Self { lo, hi }
    }

    #[inline]
    fn sqr(self) -> Self {
        let (a, b) = (self.lo * self.lo, self.hi * self.hi);
        let hi = a.max(b).next_up();
        let lo = if self.contains(0.0) {
            0.0
        } else {
            a.min(b).next_down().max(0.0)
        };
        Self { lo, hi }
    }

    #[inline]
    fn scale(self, k: f64) -> Self {
        self * Self::point(k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points spread over an interval, ends included.
    fn samples(x: Interval) -> impl Iterator<Item = f64> {
        (0..=200)
            .map(move |k| (x.lo() + (x.hi() - x.lo()) * k as f64 / 200.0).clamp(x.lo(), x.hi()))
    }

    #[test]
    fn every_operation_encloses_its_values() {
        let xs = [
            Interval::new(-1.3, 0.7),
            Interval::new(0.2, 2.9),
            Interval::new(-4.0, -0.5),
            Interval::new(1.0, 1.0),
        ];
        for a in xs {
            for b in xs {
                for x in samples(a) {
                    for y in samples(b).step_by(20) {
                        assert!((a + b).contains(x + y));
                        assert!((a - b).contains(x - y));
                        assert!((a * b).contains(x * y));
                        if !b.contains(0.0) {
                            assert!((a / b).contains(x / y));
                        }
                    }
                    assert!(a.sqr().contains(x * x));
                    assert!(a.sin().contains(math::sin(x)), "sin {a:?} at {x}");
                    assert!(a.cos().contains(math::cos(x)), "cos {a:?} at {x}");
                }
            }
        }
    }

    #[test]
    fn trigonometric_extrema_inside_the_interval_are_found() {
        // sin peaks at π/2 inside [1, 2]; its ends alone give only sin 1 ≈ 0.84.
        let s = Interval::new(1.0, 2.0).sin();
        assert_eq!(s.hi(), 1.0);
        assert!(s.lo() <= math::sin(1.0f64).min(math::sin(2.0f64)));
        // cos has its minimum at π inside [3, 3.5], and its maximum at 2π inside [6, 7].
        assert_eq!(Interval::new(3.0, 3.5).cos().lo(), -1.0);
        assert_eq!(Interval::new(6.0, 7.0).cos().hi(), 1.0);
        // Monotone piece: tight to a few ulps.
        let c = Interval::new(0.1, 0.2).cos();
        assert!(
            (c.hi() - math::cos(0.1f64)).abs() < 1e-15
                && (c.lo() - math::cos(0.2f64)).abs() < 1e-15
        );
    }

    #[test]
    fn rounding_is_outwards_and_division_by_zero_is_the_whole_line() {
        let third = Interval::point(1.0) / Interval::point(3.0);
        assert!(third.lo() < third.hi() && third.contains(1.0 / 3.0));
        let e = Interval::point(1.0) / Interval::new(-1.0, 1.0);
        assert_eq!((e.lo(), e.hi()), (f64::NEG_INFINITY, f64::INFINITY));
        // 0·∞ stays 0, so a product with the whole line still encloses.
        let z = Interval::point(0.0) * Interval::entire();
        assert!(z.contains(0.0));
        assert_eq!(Interval::new(-2.0, 3.0).sqr().lo(), 0.0);
        assert_eq!(Interval::new(-1e-12, 4.0).sqrt().lo(), 0.0);
        assert!(Interval::new(f64::NAN, 1.0).contains(1e300));
    }
}
