//! Certified bounds of the Taylor remainder of a nonlinear model over a box Ω = x0 ± h, by branch
//! and bound with interval arithmetic ([`crate::numeric`]).
//!
//! With A = J(x0) and the diagonal B2, the uncertainty input of the design model is
//! `ξ(x) = B2⁺·r(x)`, `r(x) = f(x) − f(x0) − A·(x − x0)` (paper eqs 12–18). Two readings of
//! "how large is ξ":
//!
//! - **matrix** (the paper's): `W_pj = sup_Ω |[B2⁺(J(x) − A)]_pj|`, the entrywise supremum of the
//!   mean-value matrix, so that |ξ_p| ≤ Σ_j W_pj·|Δx_j| ([`certify_matrix`]);
//! - **gain**: `α = sup_Ω ‖ξ_S(x)‖² / (Δxᵀ·D·Δx)` over a set S of rows and a diagonal weight D on
//!   the nonlinear states: the least α with ‖ξ_S‖² ≤ α·Δxᵀ D Δx pointwise, which is what the
//!   integral quadratic constraint needs ([`certify_gain`]).
//!
//! The search runs over the sub-box of the states that enter nonlinearly (the others cancel in r
//! and do not move J). A cell's upper bound comes from enclosures over the cell, its lower bound
//! from the function at the cell's centre; cells whose upper bound cannot beat the best lower
//! bound by more than the tolerance are retired, the others are bisected along their widest side
//! (relative to h). The result is a lower estimate (a value attained at a point of Ω) and an
//! upper bound that provably holds over Ω up to the stated rounding (interval arithmetic with
//! outward rounding; spectral norms from an SVD enlarged by 1e-10 relative).
//!
//! Upper bounds of the gain on a cell C (z = Δx on the nonlinear states):
//! - mean value about the centre c: `r(C) ⊂ r(c) + ([J](C) − A)·(C − c)`, then
//!   `‖ξ_S‖² ≤ Σ_p mag([ξ_p])²`, divided by the least `zᵀDz` on C;
//! - through the origin: `r(x) = ∫₀¹ (J(x0 + tΔx) − A) dt·Δx`, and x0 + tΔx stays in the hull H
//!   of C and x0, so `ξ_S = M·z` with M in the enclosure of `B2⁺([J](H) − A)`, and the gain is at
//!   most `‖ |M|·D^{-1/2} ‖₂²` (the only bound that works near x0, where zᵀDz → 0).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::numeric::{Interval, Real};

/// A nonlinear model `dx/dt = f(x)` (inputs held at their operating values) that can be
/// evaluated at points and enclosed over boxes.
pub trait RemainderModel: Sync {
    /// Number of states.
    fn n(&self) -> usize;
    /// f at a point.
    fn f(&self, x: &[f64]) -> Vec<f64>;
    /// The Jacobian at a point (row-major n × n).
    fn jacobian(&self, x: &[f64]) -> Vec<Vec<f64>>;
    /// An enclosure of f over a box.
    fn f_enclosure(&self, x: &[Interval]) -> Vec<Interval>;
    /// An enclosure of the Jacobian over a box (row-major n × n).
    fn jacobian_enclosure(&self, x: &[Interval]) -> Vec<Vec<Interval>>;
    /// Enclosures over a box of the second derivatives along the states `seeds`:
    /// `h[p][i][j] ⊇ ∂²f_p/∂x_{seeds[i]}∂x_{seeds[j]}`; `None` if the model offers none (the
    /// bounds then use first-order enclosures only, which converge more slowly).
    fn hessian_enclosure(&self, x: &[Interval], seeds: &[usize]) -> Option<Hessians> {
        let _ = (x, seeds);
        None
    }
}

/// Second-derivative enclosures, `[p][i][j]`.
pub type Hessians = Vec<Vec<Vec<Interval>>>;

/// Options of the branch and bound.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CertifyOptions {
    /// Stop refining a cell when its upper bound is within this fraction of the best lower bound.
    pub rel_tol: f64,
    /// … plus this fraction of the largest value (matrix reading: of the largest entry of the
    /// row), so that entries orders of magnitude below their row's largest cost no time.
    pub abs_tol: f64,
    /// Cells evaluated at most; beyond, the remaining cells' upper bounds are taken as they are
    /// (still a valid bound, only looser; `converged` then says false).
    pub max_cells: usize,
    /// Grid points per nonlinear dimension seeding the gain reading's lower bound.
    pub seed_grid: usize,
    /// Use second-derivative enclosures in the gain reading too (the matrix reading always
    /// uses them when the model has them): tighter cells, dearer ones.
    pub second_order: bool,
}

impl Default for CertifyOptions {
    fn default() -> Self {
        Self {
            rel_tol: 0.03,
            abs_tol: 0.005,
            max_cells: 60_000,
            seed_grid: 7,
            second_order: false,
        }
    }
}

/// Ω and the design model's linear part: what both readings need.
pub struct Region<'a> {
    /// The model.
    pub model: &'a dyn RemainderModel,
    /// Operating point.
    pub x0: &'a [f64],
    /// Half-widths of Ω (every state).
    pub half: &'a [f64],
    /// The states that enter nonlinearly (the search runs over these).
    pub nonlinear: &'a [usize],
    /// A = J(x0) of the design model.
    pub a: &'a DMatrix<f64>,
    /// The diagonal of B2⁺ (0 where B2 has a zero).
    pub b2_pinv: &'a [f64],
}

/// The matrix reading certified.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MatrixReading {
    /// Largest |[B2⁺(J − A)]_pj| found at points of Ω (n × q, q = nonlinear states).
    #[serde(serialize_with = "super::rows_ser")]
    pub lower: DMatrix<f64>,
    /// Bound that holds over Ω entry by entry.
    #[serde(serialize_with = "super::rows_ser")]
    pub upper: DMatrix<f64>,
    /// Cells evaluated.
    pub cells: usize,
    /// Whether every cell was refined to the tolerance (else `upper` is looser, still valid).
    pub converged: bool,
}

/// The gain reading of one set of rows, certified.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GainReading {
    /// Largest ‖ξ_S‖²/(zᵀDz) found at a point of Ω.
    pub lower: f64,
    /// Bound that holds over Ω.
    pub upper: f64,
    /// Where the lower estimate was attained (x − x0, every state).
    pub worst_at: Vec<f64>,
    /// Cells evaluated.
    pub cells: usize,
    /// Whether the gap closed to the tolerance.
    pub converged: bool,
}

/// What is known of f on one cell: the box, its centre, [J](C) on the nonlinear columns (n × q),
/// J at the centre (n × n, enclosed) and the second derivatives over C if the model has them.
struct CellData {
    bx: Vec<Interval>,
    centre: Vec<f64>,
    jb: Vec<Vec<Interval>>,
    jc: Option<Vec<Vec<Interval>>>,
    hb: Option<Hessians>,
}

/// A cell of the search: ends on the nonlinear states.
#[derive(Debug, Clone)]
struct Cell {
    lo: Vec<f64>,
    hi: Vec<f64>,
}

/// A cell waiting in the queue, most promising first.
struct Queued<T> {
    key: f64,
    cell: Cell,
    bound: T,
}

impl<T> PartialEq for Queued<T> {
    fn eq(&self, o: &Self) -> bool {
        self.key == o.key
    }
}
impl<T> Eq for Queued<T> {}
impl<T> PartialOrd for Queued<T> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl<T> Ord for Queued<T> {
    fn cmp(&self, o: &Self) -> Ordering {
        self.key.total_cmp(&o.key)
    }
}

impl Region<'_> {
    fn q(&self) -> usize {
        self.nonlinear.len()
    }

    fn whole(&self) -> Cell {
        let lo = self
            .nonlinear
            .iter()
            .map(|&k| self.x0[k] - self.half[k])
            .collect();
        let hi = self
            .nonlinear
            .iter()
            .map(|&k| self.x0[k] + self.half[k])
            .collect();
        Cell { lo, hi }
    }

    /// The cell as a box of every state (the linear states at x0).
    fn boxed(&self, c: &Cell) -> Vec<Interval> {
        let mut b: Vec<Interval> = self.x0.iter().map(|&v| Interval::point(v)).collect();
        for (i, &k) in self.nonlinear.iter().enumerate() {
            b[k] = Interval::new(c.lo[i], c.hi[i]);
        }
        b
    }

    /// The hull of the cell and x0.
    fn hull_with_origin(&self, c: &Cell) -> Cell {
        let lo = (0..self.q())
            .map(|i| c.lo[i].min(self.x0[self.nonlinear[i]]))
            .collect();
        let hi = (0..self.q())
            .map(|i| c.hi[i].max(self.x0[self.nonlinear[i]]))
            .collect();
        Cell { lo, hi }
    }

    fn centre(&self, c: &Cell) -> Vec<f64> {
        let mut x = self.x0.to_vec();
        for (i, &k) in self.nonlinear.iter().enumerate() {
            x[k] = 0.5 * c.lo[i] + 0.5 * c.hi[i];
        }
        x
    }

    /// Split along the widest side relative to h.
    fn split(&self, c: &Cell) -> (Cell, Cell) {
        let i = (0..self.q())
            .max_by(|&a, &b| {
                let wa = (c.hi[a] - c.lo[a]) / self.half[self.nonlinear[a]];
                let wb = (c.hi[b] - c.lo[b]) / self.half[self.nonlinear[b]];
                wa.total_cmp(&wb)
            })
            .expect("q ≥ 1");
        let m = 0.5 * c.lo[i] + 0.5 * c.hi[i];
        let (mut left, mut right) = (c.clone(), c.clone());
        left.hi[i] = m;
        right.lo[i] = m;
        (left, right)
    }

    /// The enclosures of one cell ([`CellData`]).
    fn enclose(&self, c: &Cell, second_order: bool) -> CellData {
        let bx = self.boxed(c);
        let centre = self.centre(c);
        let j = self.model.jacobian_enclosure(&bx);
        let mut jb: Vec<Vec<Interval>> = (0..self.x0.len())
            .map(|p| self.nonlinear.iter().map(|&k| j[p][k]).collect())
            .collect();
        let hb = if second_order {
            self.model.hessian_enclosure(&bx, self.nonlinear)
        } else {
            None
        };
        let jc = hb.as_ref().map(|_| {
            let pc: Vec<Interval> = centre.iter().map(|&v| Interval::point(v)).collect();
            self.model.jacobian_enclosure(&pc)
        });
        if let (Some(h), Some(jc)) = (&hb, &jc) {
            // Mean-value form J(c) + [∂J/∂x](C)·(C − c), intersected with the natural one.
            for (p, row) in jb.iter_mut().enumerate() {
                for (i, entry) in row.iter_mut().enumerate() {
                    let mut mv = jc[p][self.nonlinear[i]];
                    for (l, &k) in self.nonlinear.iter().enumerate() {
                        mv = mv + h[p][i][l] * (bx[k] - Interval::point(centre[k]));
                    }
                    *entry = entry.intersect(mv);
                }
            }
        }
        CellData {
            bx,
            centre,
            jb,
            jc,
            hb,
        }
    }

    /// |[B2⁺(J − A)]_pj| (n × q) bounded over a cell from its enclosures.
    fn deviation_bound(&self, d: &CellData) -> DMatrix<f64> {
        DMatrix::from_fn(self.x0.len(), self.q(), |p, i| {
            let k = self.nonlinear[i];
            ((d.jb[p][i] - Interval::point(self.a[(p, k)])) * Interval::point(self.b2_pinv[p]))
                .mag()
        })
    }

    /// |[B2⁺(J − A)]_pj| (n × q) at a point.
    fn deviation_at(&self, x: &[f64]) -> DMatrix<f64> {
        let j = self.model.jacobian(x);
        DMatrix::from_fn(self.x0.len(), self.q(), |p, i| {
            let k = self.nonlinear[i];
            ((j[p][k] - self.a[(p, k)]) * self.b2_pinv[p]).abs()
        })
    }

    /// The least zᵀDz at which a point's gain counts as attained: (1e-6 of Ω's size)². Closer to
    /// x0 the round-off of f (≈ 1e-15 absolute in terms of order 1) swamps the remainder, which
    /// falls like |z|², so the computed ratio there is noise, not a value of the gain.
    fn den_floor(&self, shape: &[f64]) -> f64 {
        let size: f64 = self
            .nonlinear
            .iter()
            .zip(shape)
            .map(|(&k, d)| d * self.half[k] * self.half[k])
            .sum();
        1e-12 * size
    }

    /// ‖ξ_S(x)‖² and zᵀDz at a point.
    fn gain_terms(&self, x: &[f64], f_x0: &[f64], rows: &[usize], shape: &[f64]) -> (f64, f64) {
        let fx = self.model.f(x);
        let dx: Vec<f64> = x.iter().zip(self.x0).map(|(a, b)| a - b).collect();
        let num = rows
            .iter()
            .map(|&p| {
                let lin: f64 = (0..dx.len()).map(|k| self.a[(p, k)] * dx[k]).sum();
                (self.b2_pinv[p] * (fx[p] - f_x0[p] - lin)).powi(2)
            })
            .sum();
        let den = self
            .nonlinear
            .iter()
            .zip(shape)
            .map(|(&k, d)| d * dx[k] * dx[k])
            .sum();
        (num, den)
    }
}

/// The paper's matrix reading W with a certified upper bound. `seed` (n × q), if given, is a
/// matrix of values attained at points of Ω (e.g. the sampled search), taken as the starting
/// lower bound.
pub fn certify_matrix(
    region: &Region,
    seed: Option<&DMatrix<f64>>,
    opts: &CertifyOptions,
) -> MatrixReading {
    let (n, q) = (region.x0.len(), region.q());
    let mut lower = seed
        .cloned()
        .unwrap_or_else(|| DMatrix::zeros(n, q))
        .zip_map(&region.deviation_at(region.x0), f64::max);
    let mut retired = DMatrix::<f64>::zeros(n, q);
    let mut heap = BinaryHeap::new();
    let mut cells = 0usize;
    // An entry is open while its bound exceeds its lower estimate by more than rel_tol of itself
    // plus abs_tol of the largest entry of its row (the row is what a channel's α reads); the
    // floor 1e-300 keeps bounds that are 0 up to the rounding of the enclosures from counting.
    let excess = |u: &DMatrix<f64>, l: &DMatrix<f64>| -> f64 {
        let mut worst = f64::NEG_INFINITY;
        for p in 0..u.nrows() {
            let row = l.row(p).max().max(f64::MIN_POSITIVE);
            let atol = (opts.abs_tol * row).max(1e-300);
            for j in 0..u.ncols() {
                worst = worst.max((u[(p, j)] - l[(p, j)] * (1.0 + opts.rel_tol) - atol) / row);
            }
        }
        worst
    };
    let push = |c: Cell, lower: &mut DMatrix<f64>, heap: &mut BinaryHeap<Queued<DMatrix<f64>>>| {
        let u = region.deviation_bound(&region.enclose(&c, true));
        *lower = lower.zip_map(&region.deviation_at(&region.centre(&c)), f64::max);
        heap.push(Queued {
            key: excess(&u, lower),
            cell: c,
            bound: u,
        });
    };
    push(region.whole(), &mut lower, &mut heap);
    cells += 1;
    while let Some(Queued { cell, bound, .. }) = heap.pop() {
        if excess(&bound, &lower) <= 0.0 || q == 0 {
            retired = retired.zip_map(&bound, f64::max);
            continue;
        }
        if cells + 2 > opts.max_cells {
            retired = retired.zip_map(&bound, f64::max);
            for rest in heap.drain() {
                retired = retired.zip_map(&rest.bound, f64::max);
            }
            return MatrixReading {
                upper: retired.zip_map(&lower, f64::max),
                lower,
                cells,
                converged: false,
            };
        }
        let (a, b) = region.split(&cell);
        push(a, &mut lower, &mut heap);
        push(b, &mut lower, &mut heap);
        cells += 2;
    }
    MatrixReading {
        upper: retired.zip_map(&lower, f64::max),
        lower,
        cells,
        converged: true,
    }
}

/// Largest singular value, enlarged by 1e-10 relative for the SVD's round-off.
fn norm2_up(m: &DMatrix<f64>) -> f64 {
    if m.is_empty() {
        return 0.0;
    }
    m.singular_values().max() * (1.0 + 1e-10)
}

/// A lower estimate of the gain reading `sup ‖ξ_S‖²/(zᵀDz)`: a grid of `seed_grid` points per
/// nonlinear dimension (x0 left out), polished by a compass search from the best grid point (steps
/// from one grid spacing down to 1/1024 of it, staying in Ω). Returns the value and where it is
/// attained (x − x0).
pub fn sample_gain(
    region: &Region,
    rows: &[usize],
    shape: &[f64],
    opts: &CertifyOptions,
) -> (f64, Vec<f64>) {
    let q = region.q();
    assert_eq!(shape.len(), q, "one weight per nonlinear state");
    let f_x0 = region.model.f(region.x0);
    let floor = region.den_floor(shape);
    let value = |x: &[f64]| {
        let (num, den) = region.gain_terms(x, &f_x0, rows, shape);
        if den > floor { num / den } else { 0.0 }
    };
    let g = opts.seed_grid.max(2);
    let mut x = region.x0.to_vec();
    let (mut val, mut at) = (0.0f64, region.x0.to_vec());
    for idx in 0..g.pow(q as u32) {
        let mut rem = idx;
        for &k in region.nonlinear {
            let i = rem % g;
            rem /= g;
            x[k] = region.x0[k] + region.half[k] * (2.0 * i as f64 / (g - 1) as f64 - 1.0);
        }
        let v = value(&x);
        if v > val {
            (val, at) = (v, x.clone());
        }
    }
    let mut step: Vec<f64> = region
        .nonlinear
        .iter()
        .map(|&k| 2.0 * region.half[k] / (g - 1) as f64)
        .collect();
    let floor: Vec<f64> = step.iter().map(|s| s / 1024.0).collect();
    while step.iter().zip(&floor).any(|(s, f)| s > f) {
        let mut improved = false;
        for (i, &k) in region.nonlinear.iter().enumerate() {
            for sign in [1.0, -1.0] {
                let mut y = at.clone();
                y[k] = (y[k] + sign * step[i])
                    .clamp(region.x0[k] - region.half[k], region.x0[k] + region.half[k]);
                let v = value(&y);
                if v > val {
                    (val, at, improved) = (v, y, true);
                }
            }
        }
        if !improved {
            step.iter_mut().for_each(|s| *s *= 0.5);
        }
    }
    (val, at.iter().zip(region.x0).map(|(a, b)| a - b).collect())
}

/// The gain reading `sup ‖ξ_S‖²/(zᵀDz)` of the rows `rows` with the weights `shape` (one per
/// nonlinear state, ≥ 0), certified: seeded by [`sample_gain`], then branch and bound.
pub fn certify_gain(
    region: &Region,
    rows: &[usize],
    shape: &[f64],
    opts: &CertifyOptions,
) -> GainReading {
    let q = region.q();
    let f_x0 = region.model.f(region.x0);
    let f_x0_enc = region.model.f_enclosure(
        &region
            .x0
            .iter()
            .map(|&v| Interval::point(v))
            .collect::<Vec<_>>(),
    );
    let mut best = sample_gain(region, rows, shape, opts);
    let floor = region.den_floor(shape);
    let consider = |x: &[f64], best: &mut (f64, Vec<f64>)| {
        let (num, den) = region.gain_terms(x, &f_x0, rows, shape);
        if den > floor && num / den > best.0 {
            best.0 = num / den;
            best.1 = x.iter().zip(region.x0).map(|(a, b)| a - b).collect();
        }
    };

    // Upper bound of the gain on a cell: the better of the mean-value and the origin bounds.
    let bound = |c: &Cell, current: f64| -> f64 {
        let d = region.enclose(c, opts.second_order);
        let dz: Vec<Interval> = region
            .nonlinear
            .iter()
            .map(|&k| d.bx[k] - Interval::point(region.x0[k]))
            .collect();
        let den_lo: f64 = dz
            .iter()
            .zip(shape)
            .map(|(z, w)| w * z.mig() * z.mig())
            .sum::<f64>()
            * (1.0 - 4.0 * f64::EPSILON);
        let mut ub = f64::INFINITY;
        if den_lo > 0.0 {
            let pc: Vec<Interval> = d.centre.iter().map(|&v| Interval::point(v)).collect();
            let fc = region.model.f_enclosure(&pc);
            let dc: Vec<Interval> = region
                .nonlinear
                .iter()
                .map(|&k| d.bx[k] - Interval::point(d.centre[k]))
                .collect();
            let mut num = 0.0;
            // ξ_p over C and at c (enclosed), and ∂ξ_p/∂z_j over C, for the mean-value bound
            // of the ratio itself.
            let mut xi_box = Vec::with_capacity(rows.len());
            let mut xi_c = Vec::with_capacity(rows.len());
            for &p in rows {
                // r_p(c) = f_p(c) − f_p(x0) − A_p·(c − x0).
                let mut r0 = fc[p] - f_x0_enc[p];
                for (k, &ck) in d.centre.iter().enumerate() {
                    let dk = Interval::point(ck) - Interval::point(region.x0[k]);
                    r0 = r0 - Interval::point(region.a[(p, k)]) * dk;
                }
                // First order: r(c) + ([J](C) − A)·(C − c).
                let mut first = r0;
                for (i, &k) in region.nonlinear.iter().enumerate() {
                    first = first + (d.jb[p][i] - Interval::point(region.a[(p, k)])) * dc[i];
                }
                // Second order: r(c) + (J(c) − A)·(C − c) + ½·(C − c)ᵀ[H](C)(C − c).
                let r = match (&d.hb, &d.jc) {
                    (Some(h), Some(jc)) => {
                        let mut second = r0;
                        for (i, &k) in region.nonlinear.iter().enumerate() {
                            second =
                                second + (jc[p][k] - Interval::point(region.a[(p, k)])) * dc[i];
                            let mut quad = h[p][i][i] * dc[i].sqr();
                            for l in i + 1..dc.len() {
                                quad = quad + (h[p][i][l] * dc[i] * dc[l]).scale(2.0);
                            }
                            second = second + quad.scale(0.5);
                        }
                        first.intersect(second)
                    }
                    _ => first,
                };
                let b = Interval::point(region.b2_pinv[p]);
                let xi = (r * b).mag();
                num += xi * xi;
                xi_box.push(r * b);
                xi_c.push(r0 * b);
            }
            ub = num * (1.0 + 4.0 * f64::EPSILON) / den_lo;
            // Mean value of the ratio g = num/den about c: g(c) + [∇g](C)·(C − c), with
            // ∂g/∂z_j = (2·Σ_p ξ_p·∂ξ_p/∂z_j·den − num·2·D_j·z_j)/den² enclosed over C. Second
            // order in the cell's width (the bound above is only first order, through den).
            let w = |v: f64| Interval::point(v);
            let sum_sq = |v: &[Interval]| v.iter().fold(w(0.0), |a, x| a + x.sqr());
            let den = |z: &[Interval]| {
                z.iter()
                    .zip(shape)
                    .fold(w(0.0), |a, (zj, dj)| a + zj.sqr().scale(*dj))
            };
            let zc: Vec<Interval> = region
                .nonlinear
                .iter()
                .map(|&k| w(d.centre[k]) - w(region.x0[k]))
                .collect();
            let (den_c, den_b) = (den(&zc), den(&dz));
            if den_c.lo() > 0.0 && den_b.lo() > 0.0 {
                let num_b = sum_sq(&xi_box);
                let mut g = sum_sq(&xi_c) / den_c;
                for (i, &k) in region.nonlinear.iter().enumerate() {
                    let mut dnum = w(0.0);
                    for (r, &p) in rows.iter().enumerate() {
                        let dxi = (d.jb[p][i] - w(region.a[(p, k)])) * w(region.b2_pinv[p]);
                        dnum = dnum + xi_box[r] * dxi;
                    }
                    let dg =
                        (dnum * den_b - num_b * dz[i].scale(shape[i])).scale(2.0) / den_b.sqr();
                    g = g + dg * dc[i];
                }
                ub = ub.min(g.hi());
            }
        }
        // Through the origin, where the mean-value bound cannot work: cells that reach a
        // coordinate plane of x0.
        let touches = dz
            .iter()
            .zip(shape)
            .any(|(z, w)| *w > 0.0 && z.contains(0.0));
        if touches && ub > current * (1.0 + opts.rel_tol) {
            let hull = region.hull_with_origin(c);
            let m = region.deviation_bound(&region.enclose(&hull, true));
            let mut scaled = DMatrix::zeros(rows.len(), q);
            let mut infinite = false;
            for (r, &p) in rows.iter().enumerate() {
                for i in 0..q {
                    if shape[i] > 0.0 {
                        scaled[(r, i)] = m[(p, i)] / shape[i].sqrt();
                    } else if m[(p, i)] > 0.0 {
                        infinite = true;
                    }
                }
            }
            if !infinite {
                ub = ub.min(norm2_up(&scaled).powi(2));
            }
        }
        ub
    };

    let mut heap = BinaryHeap::new();
    let whole = region.whole();
    let u = bound(&whole, best.0);
    heap.push(Queued {
        key: u,
        cell: whole,
        bound: u,
    });
    let mut cells = 1usize;
    let mut retired = 0.0f64;
    let mut converged = true;
    while let Some(Queued { cell, bound: u, .. }) = heap.pop() {
        let target = best.0 * (1.0 + opts.rel_tol) + opts.abs_tol * best.0 + 1e-300;
        if u <= target || q == 0 {
            retired = retired.max(u);
            continue;
        }
        if cells + 2 > opts.max_cells {
            retired = heap.drain().fold(retired.max(u), |m, r| m.max(r.bound));
            converged = false;
            break;
        }
        let (a, b) = region.split(&cell);
        for child in [a, b] {
            consider(&region.centre(&child), &mut best);
            let u = bound(&child, best.0);
            heap.push(Queued {
                key: u,
                cell: child,
                bound: u,
            });
        }
        cells += 2;
    }
    GainReading {
        lower: best.0,
        upper: retired.max(best.0),
        worst_at: best.1,
        cells,
        converged,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::math;
    use crate::numeric::{Dual, Real};

    /// dx0/dt = x1, dx1/dt = −sin(x0) (a pendulum) around x0 = (0, 0): r = (0, −sin x0 + x0).
    struct Pendulum;

    fn pendulum<T: Real>(x: &[T]) -> Vec<T> {
        vec![x[1], -x[0].sin()]
    }

    impl RemainderModel for Pendulum {
        fn n(&self) -> usize {
            2
        }
        fn f(&self, x: &[f64]) -> Vec<f64> {
            pendulum(x)
        }
        fn jacobian(&self, x: &[f64]) -> Vec<Vec<f64>> {
            vec![vec![0.0, 1.0], vec![-crate::numeric::math::cos(x[0]), 0.0]]
        }
        fn f_enclosure(&self, x: &[Interval]) -> Vec<Interval> {
            pendulum(x)
        }
        fn jacobian_enclosure(&self, x: &[Interval]) -> Vec<Vec<Interval>> {
            let d: Vec<Dual<Interval, 2>> = x
                .iter()
                .enumerate()
                .map(|(k, v)| Dual::variable(*v, k))
                .collect();
            pendulum(&d).iter().map(|r| r.d.to_vec()).collect()
        }
    }

    #[test]
    fn the_pendulum_has_known_suprema() {
        // Ω: |x0| ≤ 2, |x1| ≤ 0.5. Matrix reading: sup |−cos x0 + 1| = 1 − cos 2 at the ends.
        // Gain reading of row 1 with D = 1: sup (x0 − sin x0)²/x0² = (1 − sin 2/2)² at |x0| = 2.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]);
        let region = Region {
            model: &Pendulum,
            x0: &[0.0, 0.0],
            half: &[2.0, 0.5],
            nonlinear: &[0],
            a: &a,
            b2_pinv: &[0.0, 1.0],
        };
        let opts = CertifyOptions {
            rel_tol: 1e-4,
            abs_tol: 0.0,
            ..CertifyOptions::default()
        };
        let m = certify_matrix(&region, None, &opts);
        let w = 1.0 - crate::numeric::math::cos(2f64);
        assert!(m.converged, "{m:?}");
        assert!(
            m.lower[(1, 0)] <= w + 1e-15 && m.upper[(1, 0)] >= w - 1e-15,
            "{m:?}"
        );
        assert!((m.upper[(1, 0)] - w) / w < 2e-4, "{m:?}");
        assert_eq!(m.upper[(0, 0)], 0.0);

        let g = certify_gain(&region, &[1], &[1.0], &opts);
        let exact = (1.0 - crate::numeric::math::sin(2f64) / 2.0).powi(2);
        assert!(g.converged);
        assert!(
            g.lower <= exact * (1.0 + 1e-12) && g.upper >= exact,
            "{g:?}"
        );
        assert!((g.upper - exact) / exact < 2e-4, "{g:?}");
        assert!((g.worst_at[0].abs() - 2.0).abs() < 1e-9);
        // The gain reading is the sharper one: ‖ξ‖ ≤ W·|x0| with W = 1 − cos 2 ≈ 1.42, while the
        // attained gain is |1 − sin 2/2| ≈ 0.55.
        assert!(g.upper < w * w);
    }

    #[test]
    fn a_supremum_inside_the_box_is_not_missed() {
        // Around x0 = π/2 over ±2: |cos x − cos π/2| peaks at x = π (inside), W = 1; the corners
        // give only |cos(π/2 ± 2)| ≈ 0.91.
        let c = std::f64::consts::FRAC_PI_2;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -crate::numeric::math::cos(c), 0.0]);
        let region = Region {
            model: &Pendulum,
            x0: &[c, 0.0],
            half: &[2.0, 0.5],
            nonlinear: &[0],
            a: &a,
            b2_pinv: &[0.0, 1.0],
        };
        let m = certify_matrix(&region, None, &CertifyOptions::default());
        assert!(m.upper[(1, 0)] >= 1.0 && m.upper[(1, 0)] < 1.011, "{m:?}");
        assert!(m.lower[(1, 0)] > 0.99);
    }

    fn pendulum_region<'a>(x0: &'a [f64], half: &'a [f64], a: &'a DMatrix<f64>) -> Region<'a> {
        Region {
            model: &Pendulum,
            x0,
            half,
            nonlinear: &[0],
            a,
            b2_pinv: &[0.0, 1.0],
        }
    }

    /// Around x0 = π/2 over ±2.5 the gain (1 − cos z)²/z² of row 1 peaks inside, at the root z*
    /// of z·sin z = 1 − cos z (≈ 2.33), which no grid point hits: the certified upper bound must
    /// still reach it (the sampled value is below it), with the peak at ±z*.
    #[test]
    fn a_gain_peak_inside_the_box_is_bounded_above() {
        let c = std::f64::consts::FRAC_PI_2;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -crate::numeric::math::cos(c), 0.0]);
        let (x0, half) = ([c, 0.0], [2.5, 0.5]);
        let region = pendulum_region(&x0, &half, &a);
        let (mut lo, mut hi) = (2.0f64, 2.5f64);
        for _ in 0..100 {
            let m = 0.5 * (lo + hi);
            if m * math::sin(m) - (1.0 - math::cos(m)) > 0.0 {
                lo = m
            } else {
                hi = m
            }
        }
        let z = 0.5 * (lo + hi);
        let exact = ((1.0 - math::cos(z)) / z).powi(2);
        let opts = CertifyOptions {
            rel_tol: 1e-4,
            abs_tol: 0.0,
            ..CertifyOptions::default()
        };
        let (sampled, at) = sample_gain(&region, &[1], &[1.0], &opts);
        assert!(
            sampled <= exact * (1.0 + 1e-12) && sampled > exact * (1.0 - 1e-6),
            "{sampled} {exact}"
        );
        assert!((at[0].abs() - z).abs() < 1e-2, "{at:?} vs ±{z}");
        let g = certify_gain(&region, &[1], &[1.0], &opts);
        assert!(g.converged, "{g:?}");
        assert!(
            g.upper >= exact && (g.upper - exact) / exact < 2e-4,
            "{g:?} vs {exact}"
        );
        assert!(g.lower <= exact * (1.0 + 1e-12), "{g:?}");
    }

    /// Off-centre, the remainder is not symmetric: the sampled and certified gains against a
    /// dense scan of r(z)²/z², r = −sin(x0 + z) + sin x0 + cos(x0)·z, over |z| ≤ 2.
    #[test]
    fn an_off_centre_gain_matches_a_dense_scan() {
        let x0 = 0.5f64;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -math::cos(x0), 0.0]);
        let (centre, half) = ([x0, 0.0], [2.0, 0.5]);
        let region = pendulum_region(&centre, &half, &a);
        let r = |z: f64| -math::sin(x0 + z) + math::sin(x0) + math::cos(x0) * z;
        let (mut best, mut arg) = (0.0f64, 0.0f64);
        for k in 0..=400_000 {
            let z = -2.0 + 4.0 * k as f64 / 400_000.0;
            if z != 0.0 && (r(z) / z).powi(2) > best {
                (best, arg) = ((r(z) / z).powi(2), z);
            }
        }
        let opts = CertifyOptions {
            rel_tol: 1e-4,
            abs_tol: 0.0,
            ..CertifyOptions::default()
        };
        let (sampled, at) = sample_gain(&region, &[1], &[1.0], &opts);
        assert!(
            (sampled - best).abs() < 1e-6 * best,
            "{sampled} vs {best} at {arg}"
        );
        assert!((at[0] - arg).abs() < 1e-3, "{at:?} vs {arg}");
        let g = certify_gain(&region, &[1], &[1.0], &opts);
        assert!(
            g.converged && g.upper >= best && (g.upper - best) / best < 2e-4,
            "{g:?} vs {best}"
        );
        assert!((g.worst_at[0] - arg).abs() < 1e-3, "{g:?}");
    }
}
