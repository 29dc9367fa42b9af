//! The continuous algebraic Riccati equation with an indefinite quadratic term,
//! `Aᵀ·X + X·A − X·S·X + Q = 0`, solved for its stabilising solution (A − S·X Hurwitz).
//!
//! Minimax LQG needs it for S = B1·G⁻¹·B1ᵀ − B2·B2ᵀ/τ (docs/model.md §P5, (26)–(27)), which is
//! indefinite, so the usual LQR solvers that assume S ≥ 0 do not apply.
//!
//! Method: the matrix sign function of the Hamiltonian H = [[A, −S], [−Q, −Aᵀ]] (Newton
//! iteration with determinant scaling) splits off its stable invariant subspace; X follows from
//! the least-squares solve of the sign relations, and Newton (Kleinman) steps on the residual —
//! each a Lyapunov equation — refine it. Every solution is verified (finite, relative residual,
//! closed-loop stability) before it is returned.

// `!(x < limit)` is deliberate throughout: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::numeric::math;
use nalgebra::{Complex, DMatrix, Schur};
use serde::Serialize;

/// S and Q may be asymmetric by this much (relative, Frobenius) from round-off in their
/// construction; they are symmetrised before use.
const SYMMETRY_TOL: f64 = 1e-10;
/// A Hamiltonian eigenvalue with |Re λ| ≤ this·‖H‖_F counts as on the imaginary axis.
const AXIS_TOL: f64 = 1e-10;
/// The sign iteration has converged when the relative change of an iterate is below this; one
/// more (quadratically convergent) step then reaches round-off.
const SIGN_TOL: f64 = 1e-10;
/// Stagnation above round-off is accepted up to this change, since the Newton refinement and
/// the verification decide anyway; above it the iteration has failed.
const SIGN_STAGNATION: f64 = 1e-6;
const SIGN_MAX_ITER: usize = 100;
/// The largest relative residual of a returned solution.
pub const RESIDUAL_TOL: f64 = 1e-10;
/// Up to this order the Lyapunov equations are solved as one dense Kronecker system (n² unknowns);
/// above it by Bartels–Stewart on a complex Schur form.
const KRONECKER_MAX: usize = 12;

/// The stabilising solution of `Aᵀ·X + X·A − X·S·X + Q = 0`, with the figures of its
/// verification.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CareSolution {
    /// The solution, symmetric.
    #[serde(with = "rows")]
    pub x: DMatrix<f64>,
    /// ‖AᵀX + XA − XSX + Q‖_F / (‖Q‖_F + 2‖AᵀX‖_F + ‖XSX‖_F).
    pub residual: f64,
    /// The largest real part of the eigenvalues of A − S·X (negative).
    pub closed_loop_abscissa: f64,
    /// Sign-function iterations.
    pub iterations: usize,
    /// Newton refinement steps accepted.
    pub newton_steps: usize,
}

/// Why a Riccati equation has no (verified) stabilising solution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RiccatiError {
    /// Matrix shapes disagree.
    #[error("Riccati dimensions disagree: {0}")]
    Dimension(String),
    /// A non-finite input entry.
    #[error("Riccati matrix {0} has a non-finite entry")]
    NonFinite(&'static str),
    /// S or Q is not symmetric.
    #[error("Riccati matrix {name} is not symmetric (relative asymmetry {asymmetry:.2e})")]
    NotSymmetric {
        /// "S" or "Q".
        name: &'static str,
        /// ‖M − Mᵀ‖_F / ‖M‖_F.
        asymmetry: f64,
    },
    /// The Hamiltonian has an eigenvalue on (or numerically on) the imaginary axis.
    #[error(
        "the Hamiltonian has an eigenvalue on or near the imaginary axis ({re:+.3e} {im:+.3e}i, \
         |Re| ≤ {tol:.2e}): no stabilising solution"
    )]
    ImaginaryAxis {
        /// Real part of the eigenvalue nearest the axis.
        re: f64,
        /// Its imaginary part.
        im: f64,
        /// The threshold used (AXIS_TOL·‖H‖_F).
        tol: f64,
    },
    /// An eigenvalue computation did not converge.
    #[error("the eigenvalues of {0} could not be computed (QR iteration did not converge)")]
    Eigenvalues(&'static str),
    /// The sign-function iteration failed.
    #[error(
        "the matrix-sign iteration did not converge ({iterations} iterations, last relative \
         change {change:.2e})"
    )]
    SignNotConverged {
        /// Iterations done.
        iterations: usize,
        /// The last relative change of the iterate.
        change: f64,
    },
    /// The stable subspace [U1; U2] has a singular U1: it is not the graph of any X.
    #[error(
        "U1 of the stable invariant subspace is singular (reciprocal condition {rcond:.2e}): \
         no stabilising solution"
    )]
    SingularU1 {
        /// σ_min/σ_max of [W12; W22 + I].
        rcond: f64,
    },
    /// The computed X has a non-finite entry.
    #[error("the computed solution has a non-finite entry")]
    NonFiniteSolution,
    /// The verified residual is too large.
    #[error("relative residual {residual:.2e} is above {tol:.0e}")]
    ResidualTooLarge {
        /// Relative residual.
        residual: f64,
        /// Limit.
        tol: f64,
    },
    /// A − S·X is not Hurwitz.
    #[error(
        "A − S·X is not stable (spectral abscissa {abscissa:+.3e}): not the stabilising solution"
    )]
    NotStabilising {
        /// Largest real part of the eigenvalues of A − S·X.
        abscissa: f64,
    },
}

/// The stabilising solution of `Aᵀ·X + X·A − X·S·X + Q = 0`, S and Q symmetric (S may be
/// indefinite), verified: finite, relative residual below [`RESIDUAL_TOL`], A − S·X Hurwitz.
pub fn care(
    a: &DMatrix<f64>,
    s: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<CareSolution, RiccatiError> {
    let n = a.nrows();
    if n == 0 || a.ncols() != n {
        return Err(RiccatiError::Dimension(format!(
            "A is {}×{}, must be square and non-empty",
            a.nrows(),
            a.ncols()
        )));
    }
    for (name, m) in [("S", s), ("Q", q)] {
        if m.shape() != (n, n) {
            return Err(RiccatiError::Dimension(format!(
                "{name} is {}×{}, A is {n}×{n}",
                m.nrows(),
                m.ncols()
            )));
        }
    }
    for (name, m) in [("A", a), ("S", s), ("Q", q)] {
        if !m.iter().all(|v| v.is_finite()) {
            return Err(RiccatiError::NonFinite(name));
        }
    }
    for (name, m) in [("S", s), ("Q", q)] {
        let asymmetry = asymmetry(m);
        if asymmetry > SYMMETRY_TOL {
            return Err(RiccatiError::NotSymmetric { name, asymmetry });
        }
    }
    let s = symmetrised(s);
    let q = symmetrised(q);

    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&(-&s));
    h.view_mut((n, 0), (n, n)).copy_from(&(-&q));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));

    // Checked up front: an eigenvalue on the axis has no sign, and the iteration would stall or
    // split the pair arbitrarily, so this gives the clear reason.
    let tol = AXIS_TOL * h.norm();
    let eig = eigenvalues(&h).ok_or(RiccatiError::Eigenvalues("the Hamiltonian"))?;
    if let Some(l) = eig
        .iter()
        .filter(|l| l.re.abs() <= tol)
        .min_by(|x, y| x.re.abs().total_cmp(&y.re.abs()))
    {
        return Err(RiccatiError::ImaginaryAxis {
            re: l.re,
            im: l.im,
            tol,
        });
    }

    let (w, iterations) = sign(h)?;

    // (W + I)·[I; X] = 0 on the stable subspace: [W12; W22 + I]·X = −[W11 + I; W21].
    let mut m = DMatrix::zeros(2 * n, n);
    let mut rhs = DMatrix::zeros(2 * n, n);
    m.view_mut((0, 0), (n, n))
        .copy_from(&w.view((0, n), (n, n)));
    m.view_mut((n, 0), (n, n))
        .copy_from(&w.view((n, n), (n, n)));
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-w.view((0, 0), (n, n))));
    rhs.view_mut((n, 0), (n, n))
        .copy_from(&(-w.view((n, 0), (n, n))));
    for i in 0..n {
        m[(n + i, i)] += 1.0;
        rhs[(i, i)] -= 1.0;
    }
    let svd = m.svd(true, true);
    let smax = svd.singular_values.max();
    let smin = svd.singular_values.min();
    let rcond = if smax > 0.0 { smin / smax } else { 0.0 };
    // M is rank deficient exactly when U1 is singular (M·w = 0 puts [0; w] in the subspace).
    if rcond <= 4.0 * n as f64 * f64::EPSILON {
        return Err(RiccatiError::SingularU1 { rcond });
    }
    let x = svd
        .solve(&rhs, 0.0)
        .map_err(|_| RiccatiError::SingularU1 { rcond })?;
    let mut x = symmetrised(&x);
    if !x.iter().all(|v| v.is_finite()) {
        return Err(RiccatiError::NonFiniteSolution);
    }

    // Newton steps on the residual: (A − SX)ᵀ·Δ + Δ·(A − SX) = −R(X) leaves R(X + Δ) = −ΔSΔ.
    let (mut res, mut rel) = residual(a, &s, &q, &x);
    let mut newton_steps = 0;
    for _ in 0..2 {
        if !(rel > 4.0 * f64::EPSILON) {
            break;
        }
        let ac = a - &s * &x;
        let Some(d) = lyapunov(&ac, &(-&res)) else {
            break;
        };
        let xn = symmetrised(&(&x + d));
        let (res_n, rel_n) = residual(a, &s, &q, &xn);
        if !(rel_n < rel) {
            break;
        }
        x = xn;
        res = res_n;
        rel = rel_n;
        newton_steps += 1;
    }

    if !x.iter().all(|v| v.is_finite()) {
        return Err(RiccatiError::NonFiniteSolution);
    }
    if !(rel < RESIDUAL_TOL) {
        return Err(RiccatiError::ResidualTooLarge {
            residual: rel,
            tol: RESIDUAL_TOL,
        });
    }
    let abscissa = spectral_abscissa(&(a - &s * &x)).ok_or(RiccatiError::Eigenvalues("A − S·X"))?;
    if !(abscissa < 0.0) {
        return Err(RiccatiError::NotStabilising { abscissa });
    }
    Ok(CareSolution {
        x,
        residual: rel,
        closed_loop_abscissa: abscissa,
        iterations,
        newton_steps,
    })
}

/// The standard form `Aᵀ·X + X·A − X·B·R⁻¹·Bᵀ·X + Q = 0` (R symmetric and nonsingular, possibly
/// indefinite, as scipy's `solve_continuous_are` accepts), through [`care`] with S = B·R⁻¹·Bᵀ.
pub fn care_standard(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    r: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<CareSolution, RiccatiError> {
    let (n, m) = b.shape();
    if n != a.nrows() || r.shape() != (m, m) {
        return Err(RiccatiError::Dimension(format!(
            "A is {}×{}, B is {n}×{m}, R is {}×{}",
            a.nrows(),
            a.ncols(),
            r.nrows(),
            r.ncols()
        )));
    }
    for (name, mat) in [("B", b), ("R", r)] {
        if !mat.iter().all(|v| v.is_finite()) {
            return Err(RiccatiError::NonFinite(name));
        }
    }
    let asym = asymmetry(r);
    if asym > SYMMETRY_TOL {
        return Err(RiccatiError::NotSymmetric {
            name: "R",
            asymmetry: asym,
        });
    }
    let r_inv_bt = r.clone().lu().solve(&b.transpose()).ok_or_else(|| {
        RiccatiError::Dimension("R is singular: B·R⁻¹·Bᵀ is undefined".to_string())
    })?;
    care(a, &symmetrised(&(b * r_inv_bt)), q)
}

/// The solution of the Lyapunov equation `Fᵀ·X + X·F = C` (symmetric when C is), or None when
/// F has eigenvalues λi + λj ≈ 0 (no unique solution). Dense Kronecker solve for n ≤ 12,
/// Bartels–Stewart on the complex Schur form of F above.
pub fn lyapunov(f: &DMatrix<f64>, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    if f.nrows() <= KRONECKER_MAX {
        lyapunov_kronecker(f, c)
    } else {
        // nalgebra's Schur iteration can stagnate; the dense solve is slower but always works.
        lyapunov_schur(f, c).or_else(|| lyapunov_kronecker(f, c))
    }
}

/// (I ⊗ Fᵀ + Fᵀ ⊗ I)·vec X = vec C, column-major vec.
fn lyapunov_kronecker(f: &DMatrix<f64>, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = f.nrows();
    let nn = n * n;
    let mut k = DMatrix::zeros(nn, nn);
    for j in 0..n {
        for i in 0..n {
            let row = i + j * n;
            for p in 0..n {
                // (FᵀX)_ij = Σ_p F_pi X_pj;  (XF)_ij = Σ_p X_ip F_pj.
                k[(row, p + j * n)] += f[(p, i)];
                k[(row, i + p * n)] += f[(p, j)];
            }
        }
    }
    let lu = k.lu();
    let u = lu.u();
    let d = u.diagonal();
    let (dmin, dmax) = d.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), v: &f64| {
        (lo.min(v.abs()), hi.max(v.abs()))
    });
    if !(dmin > 1e-14 * dmax) {
        return None;
    }
    let rhs = DMatrix::from_column_slice(nn, 1, c.as_slice());
    let v = lu.solve(&rhs)?;
    let x = DMatrix::from_column_slice(n, n, v.as_slice());
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// F = U·T·Uᴴ (T upper triangular): Tᴴ·Y + Y·T = Uᴴ·C·U is solved entry by entry, row by row,
/// then X = Re(U·Y·Uᴴ).
fn lyapunov_schur(f: &DMatrix<f64>, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = f.nrows();
    let fc = f.map(|v| Complex::new(v, 0.0));
    let (u, t) = Schur::try_new(fc, f64::EPSILON, 100 * n * n)?.unpack();
    let cc = c.map(|v| Complex::new(v, 0.0));
    let uh = u.adjoint();
    let e = &uh * cc * &u;
    let tnorm = t.norm();
    let mut y = DMatrix::<Complex<f64>>::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let mut acc = e[(i, j)];
            for k in 0..i {
                acc -= t[(k, i)].conj() * y[(k, j)];
            }
            for k in 0..j {
                acc -= y[(i, k)] * t[(k, j)];
            }
            let den = t[(i, i)].conj() + t[(j, j)];
            if !(math::abs(den) > 1e-14 * tnorm) {
                return None;
            }
            y[(i, j)] = acc / den;
        }
    }
    let x = (&u * y * uh).map(|v| v.re);
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// sign(H) by the scaled Newton iteration Z ← (cZ + (cZ)⁻¹)/2, c = |det Z|^(−1/m).
fn sign(h: DMatrix<f64>) -> Result<(DMatrix<f64>, usize), RiccatiError> {
    let m = h.nrows();
    let mut z = h;
    let mut scaled = true;
    let mut change = f64::INFINITY;
    let mut converged = false;
    for k in 1..=SIGN_MAX_ITER {
        let lu = z.clone().lu();
        let fail = RiccatiError::SignNotConverged {
            iterations: k,
            change,
        };
        let Some(inv) = lu.try_inverse() else {
            return Err(fail);
        };
        let c = if scaled {
            let log_det: f64 = lu.u().diagonal().iter().map(|d| math::ln(d.abs())).sum();
            math::exp(-log_det / m as f64)
        } else {
            1.0
        };
        if !c.is_finite() || c == 0.0 {
            return Err(fail);
        }
        let zn = (&z * c + inv / c) * 0.5;
        change = (&zn - &z).norm() / zn.norm();
        z = zn;
        if !change.is_finite() {
            return Err(RiccatiError::SignNotConverged {
                iterations: k,
                change,
            });
        }
        if converged {
            return Ok((z, k));
        }
        // Near convergence scaling only adds noise; unscaled steps converge quadratically.
        if change < 1e-2 {
            scaled = false;
        }
        if change <= SIGN_TOL {
            converged = true;
        }
    }
    if change <= SIGN_STAGNATION {
        Ok((z, SIGN_MAX_ITER))
    } else {
        Err(RiccatiError::SignNotConverged {
            iterations: SIGN_MAX_ITER,
            change,
        })
    }
}

/// The residual matrix (X symmetric) and its relative size.
fn residual(
    a: &DMatrix<f64>,
    s: &DMatrix<f64>,
    q: &DMatrix<f64>,
    x: &DMatrix<f64>,
) -> (DMatrix<f64>, f64) {
    let atx = a.transpose() * x;
    let xsx = x * s * x;
    let res = &atx + atx.transpose() - &xsx + q;
    let scale = q.norm() + 2.0 * atx.norm() + xsx.norm();
    let rel = if scale > 0.0 { res.norm() / scale } else { 0.0 };
    (res, rel)
}

/// ‖M − Mᵀ‖_F / ‖M‖_F (0 for M = 0).
pub(crate) fn asymmetry(m: &DMatrix<f64>) -> f64 {
    let nm = m.norm();
    if nm == 0.0 {
        0.0
    } else {
        (m - m.transpose()).norm() / nm
    }
}

/// (M + Mᵀ)/2.
pub(crate) fn symmetrised(m: &DMatrix<f64>) -> DMatrix<f64> {
    (m + m.transpose()) * 0.5
}

/// The eigenvalues of a square matrix, or None if the QR iteration does not converge: balancing,
/// Householder reduction to Hessenberg form, then the shifted double-step QR iteration of
/// EISPACK's hqr. nalgebra's own Schur form is not used here because, lacking exceptional
/// shifts, it can stagnate for good (seen on Hamiltonian matrices, whose eigenvalues come in ±
/// pairs). faer's eigenvalues (already a dependency, for the modal analysis's eigenvectors) were
/// measured as a replacement: on all 179 363 matrices a default `gridfmu design` passes here both
/// converge, agree to 6.8e-16 relative (median; 2.2e-8 at worst, a clustered spectrum) and never
/// disagree on the sign of the abscissa, but faer takes 2.9× (7×7), 2.1× (14×14) and 1.9× (28×28)
/// as long per call, and the design 20–50 % more CPU time. This routine stays for speed;
/// `eigenvalues_agree_with_faer` keeps faer as its oracle.
pub(crate) fn eigenvalues(m: &DMatrix<f64>) -> Option<Vec<Complex<f64>>> {
    let n = m.nrows();
    match n {
        0 => return Some(Vec::new()),
        1 => return Some(vec![Complex::new(m[(0, 0)], 0.0)]),
        _ => {}
    }
    let mut b = m.clone();
    balance(&mut b);
    hqr(nalgebra::linalg::Hessenberg::new(b).unpack_h())
}

/// Diagonal similarity by powers of 2 making row and column norms comparable (EISPACK
/// balanc, without permutations): exact, and it sharpens the eigenvalues of badly scaled
/// matrices.
fn balance(a: &mut DMatrix<f64>) {
    let n = a.nrows();
    let mut done = false;
    while !done {
        done = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in (0..n).filter(|&j| j != i) {
                c += a[(j, i)].abs();
                r += a[(i, j)].abs();
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / 2.0;
            while c < g {
                f *= 2.0;
                c *= 4.0;
            }
            g = r * 2.0;
            while c > g {
                f /= 2.0;
                c /= 4.0;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                a.row_mut(i).scale_mut(1.0 / f);
                a.column_mut(i).scale_mut(f);
            }
        }
    }
}

/// Eigenvalues of an upper Hessenberg matrix by the Francis double-shift QR iteration with
/// exceptional shifts every 10 iterations (EISPACK hqr), or None after 60 iterations on one
/// eigenvalue.
#[allow(clippy::many_single_char_names)]
fn hqr(mut a: DMatrix<f64>) -> Option<Vec<Complex<f64>>> {
    let n = a.nrows();
    let mut w = vec![Complex::new(0.0, 0.0); n];
    let mut anorm = 0.0;
    for i in 0..n {
        for j in i.saturating_sub(1)..n {
            anorm += a[(i, j)].abs();
        }
    }
    let eps = f64::EPSILON;
    let mut nn = n as isize - 1;
    let mut t = 0.0;
    while nn >= 0 {
        let mut its = 0;
        loop {
            let nu = nn as usize;
            // Look for a negligible subdiagonal element to split the matrix.
            let mut l = nu;
            while l > 0 {
                let mut s = a[(l - 1, l - 1)].abs() + a[(l, l)].abs();
                if s == 0.0 {
                    s = anorm;
                }
                if a[(l, l - 1)].abs() <= eps * s {
                    a[(l, l - 1)] = 0.0;
                    break;
                }
                l -= 1;
            }
            let mut x = a[(nu, nu)];
            if l == nu {
                w[nu] = Complex::new(x + t, 0.0);
                nn -= 1;
                break;
            } else {
                let mut y = a[(nu - 1, nu - 1)];
                let mut ww = a[(nu, nu - 1)] * a[(nu - 1, nu)];
                if l == nu - 1 {
                    let p = 0.5 * (y - x);
                    let q = p * p + ww;
                    let mut z = q.abs().sqrt();
                    x += t;
                    if q >= 0.0 {
                        z = p + z.copysign(p);
                        w[nu - 1] = Complex::new(x + z, 0.0);
                        w[nu] = Complex::new(if z != 0.0 { x - ww / z } else { x + z }, 0.0);
                    } else {
                        w[nu] = Complex::new(x + p, -z);
                        w[nu - 1] = Complex::new(x + p, z);
                    }
                    nn -= 2;
                    break;
                } else {
                    if its == 60 {
                        return None;
                    }
                    if its > 0 && its % 10 == 0 {
                        // Exceptional shift, to break a cycle of the standard one.
                        t += x;
                        for i in 0..=nu {
                            a[(i, i)] -= x;
                        }
                        let s = a[(nu, nu - 1)].abs() + a[(nu - 1, nu - 2)].abs();
                        x = 0.75 * s;
                        y = x;
                        ww = -0.4375 * s * s;
                    }
                    its += 1;
                    // Two consecutive small subdiagonal elements: start the bulge there.
                    let (mut p, mut q, mut r);
                    let mut m = nu - 2;
                    loop {
                        let z = a[(m, m)];
                        r = x - z;
                        let s = y - z;
                        p = (r * s - ww) / a[(m + 1, m)] + a[(m, m + 1)];
                        q = a[(m + 1, m + 1)] - z - r - s;
                        r = a[(m + 2, m + 1)];
                        let s = p.abs() + q.abs() + r.abs();
                        p /= s;
                        q /= s;
                        r /= s;
                        if m == l {
                            break;
                        }
                        let u = a[(m, m - 1)].abs() * (q.abs() + r.abs());
                        let v =
                            p.abs() * (a[(m - 1, m - 1)].abs() + z.abs() + a[(m + 1, m + 1)].abs());
                        if u <= eps * v {
                            break;
                        }
                        m -= 1;
                    }
                    for i in m..nu - 1 {
                        a[(i + 2, i)] = 0.0;
                        if i != m {
                            a[(i + 2, i - 1)] = 0.0;
                        }
                    }
                    // The double QR step on rows l..=nn and columns m..=nn.
                    for k in m..nu {
                        if k != m {
                            p = a[(k, k - 1)];
                            q = a[(k + 1, k - 1)];
                            r = if k + 1 != nu { a[(k + 2, k - 1)] } else { 0.0 };
                            x = p.abs() + q.abs() + r.abs();
                            if x != 0.0 {
                                p /= x;
                                q /= x;
                                r /= x;
                            }
                        }
                        let s = (p * p + q * q + r * r).sqrt().copysign(p);
                        if s == 0.0 {
                            continue;
                        }
                        if k == m {
                            if l != m {
                                a[(k, k - 1)] = -a[(k, k - 1)];
                            }
                        } else {
                            a[(k, k - 1)] = -s * x;
                        }
                        p += s;
                        x = p / s;
                        y = q / s;
                        let z = r / s;
                        q /= p;
                        r /= p;
                        for j in k..=nu {
                            let mut pp = a[(k, j)] + q * a[(k + 1, j)];
                            if k + 1 != nu {
                                pp += r * a[(k + 2, j)];
                                a[(k + 2, j)] -= pp * z;
                            }
                            a[(k + 1, j)] -= pp * y;
                            a[(k, j)] -= pp * x;
                        }
                        let mmin = nu.min(k + 3);
                        for i in l..=mmin {
                            let mut pp = x * a[(i, k)] + y * a[(i, k + 1)];
                            if k + 1 != nu {
                                pp += z * a[(i, k + 2)];
                                a[(i, k + 2)] -= pp * r;
                            }
                            a[(i, k + 1)] -= pp * q;
                            a[(i, k)] -= pp;
                        }
                    }
                }
            }
        }
    }
    w.iter()
        .all(|z| z.re.is_finite() && z.im.is_finite())
        .then_some(w)
}

/// The largest real part of the eigenvalues (−∞ for an empty matrix).
pub fn spectral_abscissa(m: &DMatrix<f64>) -> Option<f64> {
    Some(
        eigenvalues(m)?
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max),
    )
}

/// Serde for matrices as a list of rows (`[[a11, a12], [a21, a22]]`).
pub mod rows {
    use nalgebra::DMatrix;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Write as rows.
    pub fn serialize<S: Serializer>(m: &DMatrix<f64>, s: S) -> Result<S::Ok, S::Error> {
        let v: Vec<Vec<f64>> = m.row_iter().map(|r| r.iter().copied().collect()).collect();
        v.serialize(s)
    }

    /// Read rows; all rows must have the same length (an empty list is 0×0).
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<DMatrix<f64>, D::Error> {
        let v: Vec<Vec<f64>> = Vec::deserialize(d)?;
        let cols = v.first().map_or(0, Vec::len);
        if v.iter().any(|r| r.len() != cols) {
            return Err(serde::de::Error::custom(
                "matrix rows have different lengths",
            ));
        }
        Ok(DMatrix::from_fn(v.len(), cols, |i, j| v[i][j]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator, uniform in [−1, 1).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
        fn matrix(&mut self, r: usize, c: usize) -> DMatrix<f64> {
            DMatrix::from_fn(r, c, |_, _| self.next())
        }
    }

    fn lyap_residual(f: &DMatrix<f64>, c: &DMatrix<f64>, x: &DMatrix<f64>) -> f64 {
        (f.transpose() * x + x * f - c).norm() / c.norm()
    }

    #[test]
    fn both_lyapunov_paths_agree() {
        let mut g = Lcg(7);
        for n in [1, 3, 7, 13, 20] {
            // Shift to make F Hurwitz, so λi + λj ≠ 0.
            let f = g.matrix(n, n) - DMatrix::identity(n, n) * (n as f64);
            let c = symmetrised(&g.matrix(n, n));
            let xk = lyapunov_kronecker(&f, &c).unwrap();
            let xs = lyapunov_schur(&f, &c).unwrap();
            assert!(lyap_residual(&f, &c, &xk) < 1e-13, "n {n}");
            assert!(lyap_residual(&f, &c, &xs) < 1e-13, "n {n}");
            assert!((&xk - &xs).norm() / xk.norm() < 1e-12, "n {n}");
            assert!(asymmetry(&xs) < 1e-12);
        }
    }

    #[test]
    fn lyapunov_without_unique_solution_is_refused() {
        // λ = ±1: λ1 + λ2 = 0.
        let f = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
        let c = DMatrix::identity(2, 2);
        assert!(lyapunov_kronecker(&f, &c).is_none());
        assert!(lyapunov_schur(&f, &c).is_none());
    }

    #[test]
    fn complex_schur_is_triangular() {
        let mut g = Lcg(11);
        let f = g.matrix(15, 15).map(|v| Complex::new(v, 0.0));
        let (u, t) = Schur::new(f.clone()).unpack();
        for i in 0..15 {
            for j in 0..i {
                assert!(math::abs(t[(i, j)]) < 1e-12, "T[{i},{j}] = {}", t[(i, j)]);
            }
        }
        assert!((&u * &t * u.adjoint() - f).norm() < 1e-12);
    }

    #[test]
    fn large_order_goes_through_schur_path() {
        let mut g = Lcg(3);
        let n = 16;
        let a = g.matrix(n, n);
        let b = g.matrix(n, 2);
        let s = &b * b.transpose();
        let q = DMatrix::identity(n, n);
        let sol = care(&a, &s, &q).unwrap();
        assert!(sol.residual < 1e-12, "{}", sol.residual);
        assert!(sol.closed_loop_abscissa < 0.0);
    }

    #[test]
    fn eigenvalues_of_known_matrices() {
        // Companion matrix of (s+1)(s+2)(s+3)(s² + 2s + 5) = s⁵ + 8s⁴ + 28s³ + 58s² + 67s + 30.
        let c = [8.0, 28.0, 58.0, 67.0, 30.0];
        let m = DMatrix::from_fn(5, 5, |i, j| {
            if i == 0 {
                -c[j]
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        let got = eigenvalues(&m).unwrap();
        assert_eq!(got.len(), 5);
        for w in [
            (-3.0, 0.0),
            (-2.0, 0.0),
            (-1.0, -2.0),
            (-1.0, 0.0),
            (-1.0, 2.0),
        ] {
            let w = Complex::new(w.0, w.1);
            let d = got
                .iter()
                .map(|g| math::abs(g - w))
                .fold(f64::INFINITY, f64::min);
            assert!(d < 1e-10, "{w} not in {got:?}");
        }
        // Badly scaled: balancing keeps the trace.
        let m = DMatrix::from_row_slice(3, 3, &[-1.0, 1e6, 0.0, 0.0, -2.0, 1e6, 1e-12, 0.0, -3.0]);
        let l = eigenvalues(&m).unwrap();
        let tr: f64 = l.iter().map(|z| z.re).sum();
        assert!((tr + 6.0).abs() < 1e-9);
    }

    #[test]
    fn eigenvalues_of_random_matrices_are_eigenvalues() {
        let mut g = Lcg(5);
        for n in [2, 3, 8, 14, 20, 30] {
            let m = g.matrix(n, n) * 10.0;
            let l = eigenvalues(&m).unwrap();
            assert_eq!(l.len(), n);
            let tr: f64 = l.iter().map(|z| z.re).sum();
            assert!((tr - m.trace()).abs() < 1e-10 * m.norm());
            assert!(l.iter().map(|z| z.im).sum::<f64>().abs() < 1e-10 * m.norm());
            let mc = m.map(|v| Complex::new(v, 0.0));
            for z in &l {
                let shifted = &mc - DMatrix::identity(n, n) * *z;
                let smin = shifted.singular_values().min();
                assert!(smin < 1e-12 * m.norm(), "n {n}: σ_min(M − λI) = {smin:.2e}");
            }
        }
    }

    /// faer as an independent oracle, on general matrices and on Hamiltonians as [`care`] builds
    /// them (whose ± pairs are what made nalgebra's QR stagnate).
    #[test]
    #[cfg(feature = "design")]
    fn eigenvalues_agree_with_faer() {
        let mut g = Lcg(17);
        let sorted = |mut v: Vec<Complex<f64>>| {
            v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
            v
        };
        for n in [2, 5, 7, 14, 28] {
            for kind in 0..2 {
                let m = if kind == 0 {
                    g.matrix(n, n) * 3.0
                } else {
                    let k = n / 2;
                    let (a, b) = (g.matrix(k, k), g.matrix(k, 2));
                    let mut h = DMatrix::zeros(2 * k, 2 * k);
                    h.view_mut((0, 0), (k, k)).copy_from(&a);
                    h.view_mut((0, k), (k, k)).copy_from(&(-&b * b.transpose()));
                    h.view_mut((k, 0), (k, k))
                        .copy_from(&(-DMatrix::identity(k, k)));
                    h.view_mut((k, k), (k, k)).copy_from(&(-a.transpose()));
                    h
                };
                let ours = sorted(eigenvalues(&m).unwrap());
                let nn = m.nrows();
                let theirs: Vec<Complex<f64>> = faer::Mat::<f64>::from_fn(nn, nn, |i, j| m[(i, j)])
                    .eigenvalues()
                    .unwrap()
                    .into_iter()
                    .map(|z| Complex::new(z.re, z.im))
                    .collect();
                let theirs = sorted(theirs);
                for (a, b) in ours.iter().zip(&theirs) {
                    assert!(
                        math::abs(a - b) < 1e-9 * m.norm(),
                        "n {n} kind {kind}: {a} vs faer {b}"
                    );
                }
            }
        }
    }

    #[test]
    fn rows_round_trip() {
        let m = DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        #[derive(Serialize, serde::Deserialize)]
        struct W(#[serde(with = "rows")] DMatrix<f64>);
        let s = serde_json::to_string(&W(m.clone())).unwrap();
        assert_eq!(s, "[[1.0,2.0,3.0],[4.0,5.0,6.0]]");
        let back: W = serde_json::from_str(&s).unwrap();
        assert_eq!(back.0, m);
        assert!(serde_json::from_str::<W>("[[1.0],[2.0,3.0]]").is_err());
    }

    /// Balancing must scale both ways: a row far heavier than its column (c < r/2) and the
    /// reverse. [[1, 1e6], [1e-6, 2]] (and its transpose) has λ² − 3λ + 1 = 0, λ = (3 ± √5)/2;
    /// D⁻¹·M·D with D = diag(1e6, 1) is [[1, 1], [1, 2]], so the scaling is by powers of two
    /// over twelve orders of magnitude.
    #[test]
    fn badly_scaled_matrices_keep_their_eigenvalues() {
        let want = [(3.0 - 5f64.sqrt()) / 2.0, (3.0 + 5f64.sqrt()) / 2.0];
        let m = DMatrix::from_row_slice(2, 2, &[1.0, 1e6, 1e-6, 2.0]);
        for m in [m.clone(), m.transpose()] {
            let mut l: Vec<f64> = eigenvalues(&m).unwrap().iter().map(|z| z.re).collect();
            l.sort_by(f64::total_cmp);
            for (got, want) in l.iter().zip(want) {
                assert!((got - want).abs() < 1e-12, "{l:?}");
            }
        }
        // A 3×3 with a zero column off the diagonal (skipped by balancing) and scales 1e±8:
        // block triangular, eigenvalues 5 and those of [[1, 1e8], [1e-8, 2]].
        let m = DMatrix::from_row_slice(3, 3, &[5.0, 0.0, 0.0, 3.0, 1.0, 1e8, 7.0, 1e-8, 2.0]);
        let mut l: Vec<f64> = eigenvalues(&m).unwrap().iter().map(|z| z.re).collect();
        l.sort_by(f64::total_cmp);
        let want = [want[0], want[1], 5.0];
        for (got, want) in l.iter().zip(want) {
            assert!((got - want).abs() < 1e-10, "{l:?}");
        }
    }
}
