//! The Cauchy-remainder bound of docs/model.md §P4: row by row, the worst deviation of the Jacobian from
//! its value at the operating point, over a polytope Ω of state deviations.
//!
//! `W_pj = sup_{x ∈ Ω} |[B2⁺·(J(x) − A)]_pj|`, `α* = ‖W‖₂²` (the least admissible α: ‖φ̃‖₂ ≤ ‖W‖₂
//! because each row of the mean-value matrix L is taken at its own point of Ω).
//!
//! # How the supremum is searched
//! Corners alone do not bound trigonometric terms, so:
//! 1. **Which states enter nonlinearly**: `J` at 256 deterministic pseudo-random points of the whole
//!    box; a state is nonlinear if its column of `B2⁺·(J − A)` is not zero at some point (relative
//!    threshold 1e-10). These make C̃1 (paper eq 17), and `J` depends on them only (∂²f/∂xj∂xk is
//!    symmetric), so the search runs over their sub-box.
//! 2. **Grid**: `grid_points` per nonlinear dimension (ends and centre included), every entry's
//!    maximum and where it occurs.
//! 3. **Refinement**: from each entry's best grid point, a bounded compass search (± each
//!    coordinate, step halved on failure, from half a grid spacing down to 1/256 of it). The grid's
//!    α and the refined α are both reported.

use nalgebra::DMatrix;
use serde::Serialize;

/// Options of the bound's search.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoundOptions {
    /// Grid points per nonlinear dimension (≥ 2).
    pub grid_points: usize,
    /// Refine each entry by a compass search from its best grid point.
    pub refine: bool,
}

impl Default for BoundOptions {
    fn default() -> Self {
        Self {
            grid_points: 9,
            refine: true,
        }
    }
}

/// The bound over one polytope.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Bound {
    /// Indices of the states entering nonlinearly (the rows of C̃1).
    pub nonlinear: Vec<usize>,
    /// C̃1, the 0/1 selection of those states (q × n).
    #[serde(serialize_with = "super::rows_ser")]
    pub c1_tilde: DMatrix<f64>,
    /// W (n × q).
    #[serde(serialize_with = "super::rows_ser")]
    pub w: DMatrix<f64>,
    /// α* = ‖W‖₂² after refinement.
    pub alpha: f64,
    /// α from the grid alone.
    pub alpha_grid: f64,
    /// Jacobian evaluations spent.
    pub evaluations: usize,
}

/// The bound of `jacobian` (n × n, row-major) around `x0` over the box `x0 ± half_widths`, with
/// `a = J(x0)` and the pseudo-inverse `b2_pinv` of B2.
pub fn cauchy_remainder_bound(
    jacobian: &dyn Fn(&[f64]) -> Vec<Vec<f64>>,
    x0: &[f64],
    half_widths: &[f64],
    b2_pinv: &DMatrix<f64>,
    opts: &BoundOptions,
) -> Bound {
    let n = x0.len();
    let a = to_matrix(&jacobian(x0));
    let mut evaluations = 1;
    let deviation = |x: &[f64], evals: &mut usize| -> DMatrix<f64> {
        *evals += 1;
        b2_pinv * (to_matrix(&jacobian(x)) - &a)
    };
    // 1. Which columns vary: deterministic samples of the whole box (a 64-bit LCG).
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut column_max = vec![0.0f64; n];
    let mut scale = 0.0f64;
    for _ in 0..256 {
        let x: Vec<f64> = (0..n)
            .map(|k| {
                seed = seed
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
                x0[k] + half_widths[k] * (2.0 * u - 1.0)
            })
            .collect();
        let d = deviation(&x, &mut evaluations);
        for c in 0..n {
            for r in 0..n {
                column_max[c] = column_max[c].max(d[(r, c)].abs());
            }
        }
        scale = scale.max(d.amax());
    }
    let nonlinear: Vec<usize> = (0..n)
        .filter(|&c| column_max[c] > 1e-10 * scale.max(1e-300))
        .collect();
    let q = nonlinear.len();
    let mut c1_tilde = DMatrix::zeros(q, n);
    for (r, &c) in nonlinear.iter().enumerate() {
        c1_tilde[(r, c)] = 1.0;
    }
    // 2. Grid over the nonlinear sub-box.
    let g = opts.grid_points.max(2);
    let mut best = DMatrix::<f64>::zeros(n, q);
    let mut best_at = vec![vec![x0.to_vec(); q]; n];
    let total = g.pow(q as u32);
    let mut x = x0.to_vec();
    for idx in 0..total {
        let mut rem = idx;
        for &k in &nonlinear {
            let i = rem % g;
            rem /= g;
            x[k] = x0[k] - half_widths[k] + 2.0 * half_widths[k] * i as f64 / (g - 1) as f64;
        }
        let d = deviation(&x, &mut evaluations);
        for r in 0..n {
            for (cq, &c) in nonlinear.iter().enumerate() {
                let v = d[(r, c)].abs();
                if v > best[(r, cq)] {
                    best[(r, cq)] = v;
                    best_at[r][cq] = x.clone();
                }
            }
        }
    }
    let alpha_grid = spectral_norm(&best).powi(2);
    // 3. Compass search per entry.
    if opts.refine && q > 0 {
        for r in 0..n {
            for (cq, &c) in nonlinear.iter().enumerate() {
                if best[(r, cq)] == 0.0 {
                    continue;
                }
                let mut x = best_at[r][cq].clone();
                let mut val = best[(r, cq)];
                let mut step: Vec<f64> = nonlinear
                    .iter()
                    .map(|&k| half_widths[k] / (g - 1) as f64)
                    .collect();
                let floor: Vec<f64> = step.iter().map(|s| s / 256.0).collect();
                while step.iter().zip(&floor).any(|(s, f)| s > f) {
                    let mut improved = false;
                    for (ki, &k) in nonlinear.iter().enumerate() {
                        for sign in [1.0, -1.0] {
                            let mut y = x.clone();
                            y[k] = (y[k] + sign * step[ki])
                                .clamp(x0[k] - half_widths[k], x0[k] + half_widths[k]);
                            let v = deviation(&y, &mut evaluations)[(r, c)].abs();
                            if v > val {
                                val = v;
                                x = y;
                                improved = true;
                            }
                        }
                    }
                    if !improved {
                        step.iter_mut().for_each(|s| *s *= 0.5);
                    }
                }
                best[(r, cq)] = val;
            }
        }
    }
    Bound {
        alpha: spectral_norm(&best).powi(2),
        nonlinear,
        c1_tilde,
        w: best,
        alpha_grid,
        evaluations,
    }
}

/// Largest singular value.
pub fn spectral_norm(m: &DMatrix<f64>) -> f64 {
    if m.is_empty() {
        return 0.0;
    }
    m.singular_values().max()
}

fn to_matrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    let n = rows.len();
    let m = rows.first().map_or(0, |r| r.len());
    DMatrix::from_fn(n, m, |r, c| rows[r][c])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_is_bounded_inside_the_box_not_at_its_corners() {
        // f = [x1, −sin(x0)], J = [[0, 1], [−cos x0, 0]], around x0 = π/2 over ±2 rad: the
        // deviation |cos x| peaks at x = π, inside the box; its corners give only |cos(π/2 ± 2)|.
        let jac = |x: &[f64]| vec![vec![0.0, 1.0], vec![-crate::numeric::math::cos(x[0]), 0.0]];
        let b2 = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 1.0]);
        let x0 = [std::f64::consts::FRAC_PI_2, 0.0];
        let half = [2.0, 0.3];
        let b = cauchy_remainder_bound(&jac, &x0, &half, &b2, &BoundOptions::default());
        assert_eq!(b.nonlinear, vec![0]);
        assert!((b.w[(1, 0)] - 1.0).abs() < 1e-6, "W = {}", b.w);
        let corners = crate::numeric::math::cos(x0[0] - half[0])
            .abs()
            .max(crate::numeric::math::cos(x0[0] + half[0]).abs());
        assert!(corners < 0.95, "corners alone would give {corners}");
        assert!((b.alpha - 1.0).abs() < 1e-6);
    }
}
