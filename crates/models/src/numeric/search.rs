//! One-dimensional searches shared by the models, the design and the studies:
//!
//! - [`bisect`]: bisection of a bracket on a predicate that changes once inside it (a root of a
//!   monotone function, the least level at which a condition holds, the edge of feasibility);
//! - [`golden_section_max`]: the maximiser of a unimodal function on an interval.
//!
//! Both evaluate the midpoint as `0.5·(a + b)` (bisection) or the golden-section points
//! `b − g·(b − a)`, `a + g·(b − a)` with g = (√5 − 1)/2, so that callers that used to write these
//! loops by hand get the same points bit for bit. A search in log scale passes log ends and
//! exponentiates inside the predicate.

/// When a bisection stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stop {
    /// Once the ends are at most this far apart (in the units of the ends).
    Width(f64),
    /// After exactly this many halvings.
    Iterations(usize),
}

/// Bisection between `outside` (an end where `holds` is false) and `inside` (an end where it is
/// true), in either order; neither end is evaluated. Each step evaluates `holds` at the midpoint
/// and moves the end of the same verdict there. Returns the final `(outside, inside)`.
pub fn bisect(
    mut outside: f64,
    mut inside: f64,
    stop: Stop,
    mut holds: impl FnMut(f64) -> bool,
) -> (f64, f64) {
    let mut step = |outside: &mut f64, inside: &mut f64| {
        let mid = 0.5 * (*outside + *inside);
        if holds(mid) {
            *inside = mid;
        } else {
            *outside = mid;
        }
    };
    match stop {
        Stop::Width(tol) => {
            while (inside - outside).abs() > tol {
                step(&mut outside, &mut inside);
            }
        }
        Stop::Iterations(n) => {
            for _ in 0..n {
                step(&mut outside, &mut inside);
            }
        }
    }
    (outside, inside)
}

/// The maximiser of `f` on `[a, b]` by `iterations` steps of golden-section search (`f` unimodal
/// there): the middle of the final bracket.
pub fn golden_section_max(
    (mut a, mut b): (f64, f64),
    iterations: usize,
    mut f: impl FnMut(f64) -> f64,
) -> f64 {
    let g = (5.0_f64.sqrt() - 1.0) / 2.0;
    for _ in 0..iterations {
        let x1 = b - g * (b - a);
        let x2 = a + g * (b - a);
        if f(x1) < f(x2) {
            a = x1;
        } else {
            b = x2;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisect_finds_a_square_root_from_either_side() {
        let (lo, hi) = bisect(0.0, 2.0, Stop::Width(1e-12), |x| x * x >= 2.0);
        assert!(lo < 2f64.sqrt() && 2f64.sqrt() <= hi && hi - lo <= 1e-12);
        // The same with the ends swapped: "inside" below the root.
        let (out, ins) = bisect(2.0, 0.0, Stop::Width(1e-12), |x| x * x < 2.0);
        assert!(ins < 2f64.sqrt() && 2f64.sqrt() <= out && out - ins <= 1e-12);
    }

    #[test]
    fn bisect_counts_its_iterations() {
        let mut calls = 0;
        let (lo, hi) = bisect(0.0, 1.0, Stop::Iterations(10), |x| {
            calls += 1;
            x > 0.3
        });
        assert_eq!(calls, 10);
        assert_eq!(hi - lo, 1.0 / 1024.0);
        assert!(lo <= 0.3 && 0.3 < hi);
    }

    #[test]
    fn bisect_does_not_evaluate_a_closed_bracket() {
        let (lo, hi) = bisect(1.0, 1.0, Stop::Width(0.0), |_| unreachable!());
        assert_eq!((lo, hi), (1.0, 1.0));
    }

    #[test]
    fn golden_section_finds_the_top_of_a_parabola() {
        let x = golden_section_max((0.0, 1.0), 100, |x| -(x - 0.3) * (x - 0.3));
        // The top is flat: f near x* changes by (x − x*)², so x is found to about √ε.
        assert!((x - 0.3).abs() < 1e-7, "{x}");
    }
}
