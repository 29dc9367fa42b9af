//! Minimax LQG synthesis (docs/model.md §P5) for the design model
//!
//! ```text
//! dx/dt = A·x + B1·u + B2·ξ,    y = C2·x + D2·ξ,    ζ = C1·x,
//! ```
//!
//! with the uncertainty ξ bounded by the integral quadratic constraint ‖ξ‖ ≤ ‖ζ‖ and D1 = 0 (ζ
//! has no u term), so G_τ = G and Υ_τ = 0. For each τ > 0 the X equation (27) and the Y equation
//! (26) are solved; τ is feasible when both have stabilising solutions with X > 0, Y > 0 and
//! ρ(X·Y) < τ. The controller (28)–(29) is built at the τ that minimises the cost bound V_τ (25)
//! over the feasible interval.

// `!(x < limit)` is deliberate throughout: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::numeric::math;
use crate::numeric::search::{Stop, bisect};
use nalgebra::{DMatrix, SymmetricEigen};
use serde::{Deserialize, Serialize};

use super::care::{
    RiccatiError, asymmetry, care, eigenvalues, rows, spectral_abscissa, symmetrised,
};

/// Relative tolerance of the symmetry, definiteness and rank tests on the inputs.
const INPUT_TOL: f64 = 1e-10;

/// The design model (9)–(11): n states, m inputs u, k uncertainty inputs ξ, q uncertainty
/// outputs ζ, p measured outputs y.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignModel {
    /// n×n.
    #[serde(with = "rows")]
    pub a: DMatrix<f64>,
    /// n×m, the control input.
    #[serde(with = "rows")]
    pub b1: DMatrix<f64>,
    /// n×k, the uncertainty input (diagonal 7×7 in the paper).
    #[serde(with = "rows")]
    pub b2: DMatrix<f64>,
    /// q×n, the uncertainty output, √α·C̃1.
    #[serde(with = "rows")]
    pub c1: DMatrix<f64>,
    /// p×n, the measurement.
    #[serde(with = "rows")]
    pub c2: DMatrix<f64>,
    /// p×k, the measurement's share of ξ (D2·D2ᵀ > 0).
    #[serde(with = "rows")]
    pub d2: DMatrix<f64>,
}

/// The cost weights of (23): `Δxᵀ·R·Δx + Δuᵀ·G·Δu`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Weights {
    /// n×n, symmetric ≥ 0.
    #[serde(with = "rows")]
    pub r: DMatrix<f64>,
    /// m×m, symmetric > 0.
    #[serde(with = "rows")]
    pub g: DMatrix<f64>,
}

/// What is wrong with a design model or its weights.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// Shapes disagree.
    #[error("design-model dimensions disagree: {0}")]
    Dimension(String),
    /// A non-finite entry.
    #[error("design-model matrix {0} has a non-finite entry")]
    NonFinite(&'static str),
    /// R or G is not symmetric.
    #[error("weight {name} is not symmetric (relative asymmetry {asymmetry:.2e})")]
    NotSymmetric {
        /// "R" or "G".
        name: &'static str,
        /// ‖M − Mᵀ‖_F / ‖M‖_F.
        asymmetry: f64,
    },
    /// R has a negative eigenvalue.
    #[error("weight R is not positive semidefinite (least eigenvalue {min_eig:.3e})")]
    RNotPsd {
        /// Least eigenvalue.
        min_eig: f64,
    },
    /// G has a non-positive eigenvalue.
    #[error("weight G is not positive definite (least eigenvalue {min_eig:.3e})")]
    GNotPd {
        /// Least eigenvalue.
        min_eig: f64,
    },
    /// Γ = D2·D2ᵀ is singular.
    #[error(
        "singular D2·D2ᵀ (eigenvalues from {min_eig:.3e} to {max_eig:.3e}): the theory needs \
         D2·D2ᵀ > 0, give every measurement some share of ξ"
    )]
    SingularGamma {
        /// Least eigenvalue of D2·D2ᵀ.
        min_eig: f64,
        /// Largest eigenvalue of D2·D2ᵀ.
        max_eig: f64,
    },
    /// (A, B1) is not stabilisable.
    #[error(
        "(A, B1) is not stabilisable: the mode λ = {re:+.6e} {im:+.6e}i is not controllable \
         (PBH: σ_min[A − λI, B1] = {sigma:.2e})"
    )]
    NotStabilisable {
        /// Re λ.
        re: f64,
        /// Im λ.
        im: f64,
        /// The least singular value of the PBH matrix, relative to its scale.
        sigma: f64,
    },
    /// (C2, A) is not detectable.
    #[error(
        "(C2, A) is not detectable: the mode λ = {re:+.6e} {im:+.6e}i is not observable \
         (PBH: σ_min[A − λI; C2] = {sigma:.2e})"
    )]
    NotDetectable {
        /// Re λ.
        re: f64,
        /// Im λ.
        im: f64,
        /// The least singular value of the PBH matrix, relative to its scale.
        sigma: f64,
    },
    /// The eigenvalues of A could not be computed.
    #[error("the eigenvalues of A could not be computed")]
    Eigenvalues,
}

/// The condition that makes one τ infeasible.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Infeasible {
    /// τ must be positive and finite.
    #[error("τ = {0} is not a positive finite number")]
    InvalidTau(f64),
    /// The model or weights are invalid (τ does not matter).
    #[error("{0}")]
    Model(ModelError),
    /// (27) has no verified stabilising solution.
    #[error("the X equation (27) has no stabilising solution: {0}")]
    XRiccati(RiccatiError),
    /// (26) has no verified stabilising solution.
    #[error("the Y equation (26) has no stabilising solution: {0}")]
    YRiccati(RiccatiError),
    /// X is not positive definite.
    #[error("X is not positive definite (least eigenvalue {min_eig:.3e})")]
    XNotPositive {
        /// Least eigenvalue of X.
        min_eig: f64,
    },
    /// Y is not positive definite.
    #[error("Y is not positive definite (least eigenvalue {min_eig:.3e})")]
    YNotPositive {
        /// Least eigenvalue of Y.
        min_eig: f64,
    },
    /// The coupling condition fails.
    #[error("ρ(X·Y) = {rho:.6e} ≥ τ = {tau:.6e} (ratio {:.4})", rho / tau)]
    SpectralRadius {
        /// ρ(X·Y).
        rho: f64,
        /// τ.
        tau: f64,
    },
}

impl Infeasible {
    /// How far along the chain of conditions this failure got, then how close it came (larger is
    /// closer to feasibility): the basis of the reason given for an empty interval.
    fn closeness(&self) -> (u8, f64) {
        match self {
            Self::InvalidTau(_) | Self::Model(_) => (0, 0.0),
            Self::XRiccati(_) => (1, 0.0),
            Self::YRiccati(_) => (2, 0.0),
            Self::XNotPositive { min_eig } => (3, *min_eig),
            Self::YNotPositive { min_eig } => (4, *min_eig),
            Self::SpectralRadius { rho, tau } => (5, -rho / tau),
        }
    }
}

/// Why no design could be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MinimaxError {
    /// The model or weights are invalid.
    #[error("invalid design model: {0}")]
    Model(#[from] ModelError),
    /// Bad search options.
    #[error("invalid τ-search options: {0}")]
    Options(String),
    /// No τ on the search range is feasible.
    #[error("no feasible minimax LQG controller: {reason}")]
    Infeasible {
        /// What failed, at the τ closest to feasibility.
        reason: String,
    },
}

/// The τ search: a log grid on [tau_min, tau_max], then bisection of the ends and a
/// golden-section search of V_τ to a relative tolerance in τ. Fields missing from a serialized
/// form take their defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MinimaxOptions {
    /// Lower end of the scan.
    pub tau_min: f64,
    /// Upper end of the scan.
    pub tau_max: f64,
    /// Grid points (log-spaced, ≥ 2).
    pub points: usize,
    /// Relative tolerance in τ of the bisections and of the line search.
    pub rel_tol: f64,
}

impl Default for MinimaxOptions {
    fn default() -> Self {
        Self {
            tau_min: 1e-6,
            tau_max: 1e6,
            points: 200,
            rel_tol: 1e-6,
        }
    }
}

/// Everything computed at one feasible τ.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TauSolution {
    /// τ.
    pub tau: f64,
    /// The cost bound V_τ (25).
    pub v_tau: f64,
    /// Stabilising solution of (27).
    #[serde(with = "rows")]
    pub x: DMatrix<f64>,
    /// Stabilising solution of (26).
    #[serde(with = "rows")]
    pub y: DMatrix<f64>,
    /// State feedback K = −G⁻¹·B1ᵀ·X (m×n).
    #[serde(with = "rows")]
    pub k: DMatrix<f64>,
    /// Observer gain L = (I − Y·X/τ)⁻¹·(Y·C2ᵀ + B2·D2ᵀ)·Γ⁻¹ (n×p).
    #[serde(with = "rows")]
    pub l: DMatrix<f64>,
    /// Controller Ac = A + B1·K − L·C2 + (B2 − L·D2)·B2ᵀ·X/τ.
    #[serde(with = "rows")]
    pub ac: DMatrix<f64>,
    /// Controller Bc = L (acting on y itself; the paper's Fig. 1 form has −L on Vref − Vtr).
    #[serde(with = "rows")]
    pub bc: DMatrix<f64>,
    /// Controller Cc = K.
    #[serde(with = "rows")]
    pub cc: DMatrix<f64>,
    /// Least eigenvalue of X.
    pub x_min_eig: f64,
    /// Least eigenvalue of Y.
    pub y_min_eig: f64,
    /// ρ(X·Y) (< τ).
    pub rho_xy: f64,
    /// Relative residual of (27).
    pub x_residual: f64,
    /// Relative residual of (26).
    pub y_residual: f64,
    /// Spectral abscissa of the X equation's closed loop A − (B1G⁻¹B1ᵀ − B2B2ᵀ/τ)·X.
    pub x_abscissa: f64,
    /// Spectral abscissa of the Y equation's closed loop.
    pub y_abscissa: f64,
}

/// The minimax LQG controller at the τ minimising V_τ, with the search record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MinimaxDesign {
    /// The feasible interval found (its ends are feasible).
    pub tau_interval: (f64, f64),
    /// τ*.
    pub tau: f64,
    /// V_τ*.
    pub v_tau: f64,
    /// X at τ*.
    #[serde(with = "rows")]
    pub x: DMatrix<f64>,
    /// Y at τ*.
    #[serde(with = "rows")]
    pub y: DMatrix<f64>,
    /// K at τ*.
    #[serde(with = "rows")]
    pub k: DMatrix<f64>,
    /// L at τ*.
    #[serde(with = "rows")]
    pub l: DMatrix<f64>,
    /// Controller Ac.
    #[serde(with = "rows")]
    pub ac: DMatrix<f64>,
    /// Controller Bc = L.
    #[serde(with = "rows")]
    pub bc: DMatrix<f64>,
    /// Controller Cc = K.
    #[serde(with = "rows")]
    pub cc: DMatrix<f64>,
    /// ρ(X·Y) at τ*.
    pub rho_xy: f64,
    /// Relative residuals of (27) and (26) at τ*.
    pub residuals: (f64, f64),
    /// Spectral abscissa of the design model in closed loop with the controller (ξ = 0).
    pub closed_loop_abscissa: f64,
    /// Number of τ at which (26)–(27) were solved.
    pub solves: usize,
    /// The coarse scan: (τ, V_τ if feasible).
    pub scan: Vec<(f64, Option<f64>)>,
    /// Remarks on the search (clipped interval, several feasible pieces).
    pub notes: Vec<String>,
}

/// Check shapes, finiteness, R ≥ 0, G > 0, D2·D2ᵀ > 0, (A, B1) stabilisable and (C2, A)
/// detectable (PBH test on every eigenvalue with Re λ ≥ −tol).
pub fn validate(model: &DesignModel, weights: &Weights) -> Result<(), ModelError> {
    let DesignModel {
        a,
        b1,
        b2,
        c1,
        c2,
        d2,
    } = model;
    let n = a.nrows();
    let (m, k, p) = (b1.ncols(), b2.ncols(), c2.nrows());
    let shape = |name: &str, mat: &DMatrix<f64>, r: usize, c: usize| {
        if mat.shape() == (r, c) {
            Ok(())
        } else {
            Err(ModelError::Dimension(format!(
                "{name} is {}×{}, expected {r}×{c} (n = {n} states, m = {m} inputs, k = {k} \
                 uncertainty inputs, p = {p} outputs)",
                mat.nrows(),
                mat.ncols()
            )))
        }
    };
    if n == 0 {
        return Err(ModelError::Dimension("A is empty".into()));
    }
    if m == 0 || p == 0 || k == 0 {
        return Err(ModelError::Dimension(format!(
            "B1 has {m} columns, B2 {k}, C2 {p} rows: each needs at least one"
        )));
    }
    shape("A", a, n, n)?;
    shape("B1", b1, n, m)?;
    shape("B2", b2, n, k)?;
    shape("C1", c1, c1.nrows(), n)?;
    shape("C2", c2, p, n)?;
    shape("D2", d2, p, k)?;
    shape("R", &weights.r, n, n)?;
    shape("G", &weights.g, m, m)?;
    for (name, mat) in [
        ("A", a),
        ("B1", b1),
        ("B2", b2),
        ("C1", c1),
        ("C2", c2),
        ("D2", d2),
        ("R", &weights.r),
        ("G", &weights.g),
    ] {
        if !mat.iter().all(|v| v.is_finite()) {
            return Err(ModelError::NonFinite(name));
        }
    }
    for (name, mat) in [("R", &weights.r), ("G", &weights.g)] {
        let asym = asymmetry(mat);
        if asym > INPUT_TOL {
            return Err(ModelError::NotSymmetric {
                name,
                asymmetry: asym,
            });
        }
    }
    let (r_min, r_max) = eig_range(&weights.r);
    if r_min < -INPUT_TOL * r_max.abs().max(f64::MIN_POSITIVE) {
        return Err(ModelError::RNotPsd { min_eig: r_min });
    }
    let (g_min, g_max) = eig_range(&weights.g);
    if !(g_min > INPUT_TOL * g_max) {
        return Err(ModelError::GNotPd { min_eig: g_min });
    }
    let (y_min, y_max) = eig_range(&(d2 * d2.transpose()));
    if !(y_min > INPUT_TOL * y_max) {
        return Err(ModelError::SingularGamma {
            min_eig: y_min,
            max_eig: y_max,
        });
    }

    // PBH: λ is uncontrollable iff [A − λI, B1] loses rank (dually for C2).
    let eig = eigenvalues(a).ok_or(ModelError::Eigenvalues)?;
    let a_norm = a.norm().max(1.0);
    let re_tol = INPUT_TOL * a_norm;
    for l in eig.iter().filter(|l| l.re >= -re_tol) {
        let shifted = a.map(nalgebra::Complex::from) - DMatrix::identity(n, n) * *l;
        let mut ctrl = DMatrix::zeros(n, n + m);
        ctrl.view_mut((0, 0), (n, n)).copy_from(&shifted);
        ctrl.view_mut((0, n), (n, m))
            .copy_from(&b1.map(nalgebra::Complex::from));
        let scale = a_norm.max(b1.norm());
        let sigma = ctrl.singular_values().min() / scale;
        if sigma <= INPUT_TOL {
            return Err(ModelError::NotStabilisable {
                re: l.re,
                im: l.im,
                sigma,
            });
        }
        let mut obs = DMatrix::zeros(n + p, n);
        obs.view_mut((0, 0), (n, n)).copy_from(&shifted);
        obs.view_mut((n, 0), (p, n))
            .copy_from(&c2.map(nalgebra::Complex::from));
        let scale = a_norm.max(c2.norm());
        let sigma = obs.singular_values().min() / scale;
        if sigma <= INPUT_TOL {
            return Err(ModelError::NotDetectable {
                re: l.re,
                im: l.im,
                sigma,
            });
        }
    }
    Ok(())
}

/// (least, largest) eigenvalue of a symmetric matrix.
fn eig_range(m: &DMatrix<f64>) -> (f64, f64) {
    let e = SymmetricEigen::new(symmetrised(m)).eigenvalues;
    (e.min(), e.max())
}

/// The τ-independent products, computed once per model.
struct Prepared {
    model: DesignModel,
    r: DMatrix<f64>,
    /// B1·G⁻¹·B1ᵀ.
    s_control: DMatrix<f64>,
    /// G⁻¹·B1ᵀ.
    g_inv_b1t: DMatrix<f64>,
    /// B2·B2ᵀ.
    b2b2t: DMatrix<f64>,
    /// C1ᵀ·C1.
    c1tc1: DMatrix<f64>,
    /// Γ⁻¹ = (D2·D2ᵀ)⁻¹.
    gamma_inv: DMatrix<f64>,
    /// B2·D2ᵀ.
    b2d2t: DMatrix<f64>,
    /// (A − B2D2ᵀΓ⁻¹C2)ᵀ.
    a_bar_t: DMatrix<f64>,
    /// C2ᵀ·Γ⁻¹·C2.
    c2_gamma_c2: DMatrix<f64>,
    /// B2·(I − D2ᵀΓ⁻¹D2)·B2ᵀ.
    q_y: DMatrix<f64>,
}

impl Prepared {
    fn new(model: &DesignModel, weights: &Weights) -> Result<Self, ModelError> {
        validate(model, weights)?;
        let DesignModel {
            a,
            b1,
            b2,
            c1,
            c2,
            d2,
            ..
        } = model;
        let k = b2.ncols();
        // Both are positive definite after validate; a Cholesky failure can only be a borderline
        // case at round-off, reported as the same error.
        let g_inv = symmetrised(
            &symmetrised(&weights.g)
                .cholesky()
                .ok_or(ModelError::GNotPd {
                    min_eig: eig_range(&weights.g).0,
                })?
                .inverse(),
        );
        let gamma = symmetrised(&(d2 * d2.transpose()));
        let (min_eig, max_eig) = eig_range(&gamma);
        let gamma_inv = symmetrised(
            &gamma
                .cholesky()
                .ok_or(ModelError::SingularGamma { min_eig, max_eig })?
                .inverse(),
        );
        let g_inv_b1t = &g_inv * b1.transpose();
        let b2d2t = b2 * d2.transpose();
        let a_bar = a - &b2d2t * &gamma_inv * c2;
        let proj = DMatrix::identity(k, k) - d2.transpose() * &gamma_inv * d2;
        Ok(Self {
            model: model.clone(),
            r: symmetrised(&weights.r),
            s_control: symmetrised(&(b1 * &g_inv_b1t)),
            g_inv_b1t,
            b2b2t: symmetrised(&(b2 * b2.transpose())),
            c1tc1: symmetrised(&(c1.transpose() * c1)),
            b2d2t,
            a_bar_t: a_bar.transpose(),
            c2_gamma_c2: symmetrised(&(c2.transpose() * &gamma_inv * c2)),
            q_y: symmetrised(&(b2 * proj * b2.transpose())),
            gamma_inv,
        })
    }

    /// X (27) and Y (26) with the disturbance terms at `t2` (= τ at the paper's level, τ·γ² at
    /// the H∞ level γ), the weights at τ; checks X > 0, Y > 0, ρ(XY) < t2.
    fn riccati_pair(&self, tau: f64, t2: f64) -> Result<RiccatiPair, Infeasible> {
        if !(tau > 0.0 && tau.is_finite() && t2 > 0.0 && t2.is_finite()) {
            return Err(Infeasible::InvalidTau(tau));
        }
        let a = &self.model.a;
        let r_tau = &self.r + &self.c1tc1 * tau;
        let sx = &self.s_control - &self.b2b2t / t2;
        let xs = care(a, &sx, &r_tau).map_err(Infeasible::XRiccati)?;
        let sy = &self.c2_gamma_c2 - &r_tau / t2;
        let ys = care(&self.a_bar_t, &sy, &self.q_y).map_err(Infeasible::YRiccati)?;
        let (x_min_eig, _) = eig_range(&xs.x);
        if !(x_min_eig > 0.0) {
            return Err(Infeasible::XNotPositive { min_eig: x_min_eig });
        }
        let (y_min_eig, _) = eig_range(&ys.x);
        if !(y_min_eig > 0.0) {
            return Err(Infeasible::YNotPositive { min_eig: y_min_eig });
        }
        let rho = coupling(&xs.x, &ys.x).ok_or(Infeasible::XNotPositive { min_eig: x_min_eig })?;
        if !(rho < t2) {
            return Err(Infeasible::SpectralRadius { rho, tau: t2 });
        }
        Ok(RiccatiPair {
            r_tau,
            xs,
            ys,
            x_min_eig,
            y_min_eig,
            rho,
        })
    }

    /// One Riccati condition alone, disturbance terms at `t2`, weights at τ.
    fn part_holds(&self, part: Part, tau: f64, t2: f64) -> bool {
        if !(tau > 0.0 && tau.is_finite() && t2 > 0.0 && t2.is_finite()) {
            return false;
        }
        let r_tau = &self.r + &self.c1tc1 * tau;
        let sol = match part {
            Part::X => care(&self.model.a, &(&self.s_control - &self.b2b2t / t2), &r_tau),
            Part::Y => care(&self.a_bar_t, &(&self.c2_gamma_c2 - &r_tau / t2), &self.q_y),
        };
        sol.is_ok_and(|s| eig_range(&s.x).0 > 0.0)
    }

    /// Each condition on its own at one τ (not stopping at the first that fails).
    fn conditions(&self, tau: f64) -> TauConditions {
        let a = &self.model.a;
        let r_tau = &self.r + &self.c1tc1 * tau;
        let positive = |r: Result<super::care::CareSolution, RiccatiError>| match r {
            Ok(s) => {
                let (m, _) = eig_range(&s.x);
                if m > 0.0 { Ok(s.x) } else { Err(()) }
            }
            Err(_) => Err(()),
        };
        let x = positive(care(a, &(&self.s_control - &self.b2b2t / tau), &r_tau));
        let y = positive(care(
            &self.a_bar_t,
            &(&self.c2_gamma_c2 - &r_tau / tau),
            &self.q_y,
        ));
        let rho_over_tau = match (&x, &y) {
            (Ok(x), Ok(y)) => coupling(x, y).map(|r| r / tau),
            _ => None,
        };
        TauConditions {
            tau,
            x: x.is_ok(),
            y: y.is_ok(),
            rho_over_tau,
        }
    }

    fn solve(&self, tau: f64) -> Result<TauSolution, Infeasible> {
        let DesignModel {
            a, b1, b2, c2, d2, ..
        } = &self.model;
        let n = a.nrows();
        let RiccatiPair {
            r_tau,
            xs,
            ys,
            x_min_eig,
            y_min_eig,
            rho,
        } = self.riccati_pair(tau, tau)?;
        let (x, y) = (xs.x.clone(), ys.x.clone());
        let m_inv = (DMatrix::identity(n, n) - &y * &x / tau)
            .lu()
            .try_inverse()
            .ok_or(Infeasible::SpectralRadius { rho, tau })?;
        let p = &y * c2.transpose() + &self.b2d2t;
        let v_tau = 0.5
            * ((&y * &r_tau).trace()
                + (&p * &self.gamma_inv * p.transpose() * &x * &m_inv).trace());
        let k = -(&self.g_inv_b1t * &x);
        let l = &m_inv * &p * &self.gamma_inv;
        let ac = a + b1 * &k - &l * c2 + (b2 - &l * d2) * b2.transpose() * &x / tau;
        Ok(TauSolution {
            tau,
            v_tau,
            bc: l.clone(),
            cc: k.clone(),
            x,
            y,
            k,
            l,
            ac,
            x_min_eig,
            y_min_eig,
            rho_xy: rho,
            x_residual: xs.residual,
            y_residual: ys.residual,
            x_abscissa: xs.closed_loop_abscissa,
            y_abscissa: ys.closed_loop_abscissa,
        })
    }
}

/// The two Riccati solutions at one τ and the figures of the conditions.
struct RiccatiPair {
    r_tau: DMatrix<f64>,
    xs: super::care::CareSolution,
    ys: super::care::CareSolution,
    x_min_eig: f64,
    y_min_eig: f64,
    rho: f64,
}

/// ρ(X·Y) = λmax(LᵀYL) for X = LLᵀ: a symmetric eigenproblem, real by construction.
fn coupling(x: &DMatrix<f64>, y: &DMatrix<f64>) -> Option<f64> {
    let lx = x.clone().cholesky()?.unpack();
    Some(eig_range(&(lx.transpose() * y * &lx)).1)
}

/// Which of the conditions hold at one τ, each on its own.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TauConditions {
    /// τ.
    pub tau: f64,
    /// (27) has a stabilising solution X > 0.
    pub x: bool,
    /// (26) has a stabilising solution Y > 0.
    pub y: bool,
    /// ρ(X·Y)/τ where both exist (feasible iff < 1).
    pub rho_over_tau: Option<f64>,
}

/// A design model prepared once for many τ: the paper's conditions at τ, the H∞ level γ of the
/// same problem, and each condition on its own.
pub struct Problem(Prepared);

impl Problem {
    /// Validate the model and weights and form the τ-independent products.
    pub fn new(model: &DesignModel, weights: &Weights) -> Result<Self, ModelError> {
        Prepared::new(model, weights).map(Self)
    }

    /// (26)–(27) at τ, the conditions, V_τ and the controller.
    pub fn solve(&self, tau: f64) -> Result<TauSolution, Infeasible> {
        self.0.solve(tau)
    }

    /// Whether the conditions hold at τ with the uncertainty weighted 1/γ² (the H∞ level γ of
    /// the scaled problem: X from R_τ − X(B1G⁻¹B1ᵀ − B2B2ᵀ/(τγ²))X, Y from
    /// −Y(C2ᵀΓ⁻¹C2 − R_τ/(τγ²))Y + B2B2ᵀ, ρ(XY) < τγ²). γ = 1 is the paper's test; feasibility
    /// is monotone in γ.
    pub fn holds_at_level(&self, tau: f64, gamma: f64) -> Result<(), Infeasible> {
        self.0.riccati_pair(tau, tau * gamma * gamma).map(|_| ())
    }

    /// Whether one of the two Riccati conditions alone holds at level γ: (27) with X > 0
    /// ([`Part::X`], the state-feedback half), or (26) with Y > 0 ([`Part::Y`], the filter half).
    pub fn part_holds_at_level(&self, part: Part, tau: f64, gamma: f64) -> bool {
        self.0.part_holds(part, tau, tau * gamma * gamma)
    }

    /// Each condition on its own at τ.
    pub fn conditions(&self, tau: f64) -> TauConditions {
        self.0.conditions(tau)
    }
}

/// One half of the conditions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Part {
    /// (27): a stabilising X > 0.
    X,
    /// (26): a stabilising Y > 0.
    Y,
}

/// Where along τ each of the paper's conditions holds, on a log grid: the record that says why no
/// controller exists (or how close one is).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionMap {
    /// The grid's ends and size.
    pub tau_range: (f64, f64, usize),
    /// The least and largest τ of the grid at which (27) has a stabilising X > 0.
    pub x_holds: Option<(f64, f64)>,
    /// … at which (26) has a stabilising Y > 0.
    pub y_holds: Option<(f64, f64)>,
    /// The least ρ(XY)/τ where both exist, and its τ (feasible iff < 1).
    pub least_coupling: Option<(f64, f64)>,
    /// Grid points where all three hold.
    pub feasible_points: usize,
    /// The same, in words.
    pub summary: String,
}

/// Each condition on its own over the τ grid of `opts`.
pub fn condition_map(problem: &Problem, opts: &MinimaxOptions) -> ConditionMap {
    let n = opts.points.max(2);
    let (l0, l1) = (math::ln(opts.tau_min), math::ln(opts.tau_max));
    let conds: Vec<TauConditions> = (0..n)
        .map(|i| problem.conditions(math::exp(l0 + (l1 - l0) * i as f64 / (n - 1) as f64)))
        .collect();
    let range = |f: &dyn Fn(&TauConditions) -> bool| {
        let hits: Vec<f64> = conds.iter().filter(|c| f(c)).map(|c| c.tau).collect();
        hits.first().map(|a| (*a, *hits.last().expect("non-empty")))
    };
    let x_holds = range(&|c| c.x);
    let y_holds = range(&|c| c.y);
    let least_coupling = conds
        .iter()
        .filter_map(|c| c.rho_over_tau.map(|r| (c.tau, r)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let feasible_points = conds
        .iter()
        .filter(|c| c.rho_over_tau.is_some_and(|r| r < 1.0))
        .count();
    let show = |r: Option<(f64, f64)>| {
        r.map_or("at no τ".to_string(), |(a, b)| {
            format!("for τ in [{a:.3e}, {b:.3e}]")
        })
    };
    let summary = match (x_holds, y_holds, least_coupling) {
        (_, _, Some((t, r))) if r < 1.0 => format!(
            "feasible at {feasible_points} of {n} grid points (least ρ(XY)/τ = {r:.3} at τ = {t:.3e})"
        ),
        (_, _, Some((t, r))) => format!(
            "(27) X holds {}, (26) Y holds {}; where both hold ρ(XY) < τ fails, by {r:.3}× at best (τ = {t:.3e})",
            show(x_holds),
            show(y_holds)
        ),
        _ => format!(
            "(27) X holds {}, (26) Y holds {}: never both at one τ",
            show(x_holds),
            show(y_holds)
        ),
    };
    ConditionMap {
        tau_range: (opts.tau_min, opts.tau_max, n),
        x_holds,
        y_holds,
        least_coupling,
        feasible_points,
        summary,
    }
}

/// Solve (26)–(27) at one τ and check the conditions; on success, V_τ and the controller.
pub fn solve_tau(
    model: &DesignModel,
    weights: &Weights,
    tau: f64,
) -> Result<TauSolution, Infeasible> {
    Prepared::new(model, weights)
        .map_err(Infeasible::Model)?
        .solve(tau)
}

/// The feasible τ interval: a log-grid scan, then bisection of both ends to `rel_tol`.
pub fn feasible_interval(
    model: &DesignModel,
    weights: &Weights,
    opts: &MinimaxOptions,
) -> Result<(f64, f64), MinimaxError> {
    let prep = Prepared::new(model, weights)?;
    let mut search = Search::new(&prep, opts)?;
    search.interval().map(|iv| (iv.lo.tau, iv.hi.tau))
}

/// The minimax LQG controller: the feasible interval, then a golden-section search of V_τ in
/// log τ, bracketed by the coarse scan (V_τ may grow without bound at both ends).
pub fn optimise(
    model: &DesignModel,
    weights: &Weights,
    opts: &MinimaxOptions,
) -> Result<MinimaxDesign, MinimaxError> {
    let prep = Prepared::new(model, weights)?;
    let mut search = Search::new(&prep, opts)?;
    let iv = search.interval()?;

    // Candidates in τ order: the refined ends and the feasible grid points between them.
    let mut cands: Vec<(f64, f64)> = vec![(iv.lo.tau, iv.lo.v_tau)];
    cands.extend(
        search
            .scan
            .iter()
            .filter_map(|(t, v)| v.map(|v| (*t, v)))
            .filter(|(t, _)| *t > iv.lo.tau && *t < iv.hi.tau),
    );
    cands.push((iv.hi.tau, iv.hi.v_tau));
    let best = (0..cands.len())
        .min_by(|&i, &j| cands[i].1.total_cmp(&cands[j].1))
        .expect("two candidates at least");
    let mut best_sol = if iv.lo.v_tau <= iv.hi.v_tau {
        iv.lo.clone()
    } else {
        iv.hi.clone()
    };
    let (lo, hi) = (
        math::ln(cands[best.saturating_sub(1)].0),
        math::ln(cands[(best + 1).min(cands.len() - 1)].0),
    );

    // Golden section on u = ln τ; an infeasible probe (possible only at the very ends) counts
    // as +∞.
    let mut eval = |u: f64, best_sol: &mut TauSolution| -> f64 {
        match search.solve(math::exp(u)) {
            Ok(s) => {
                let v = s.v_tau;
                if v < best_sol.v_tau {
                    *best_sol = s;
                }
                v
            }
            Err(_) => f64::INFINITY,
        }
    };
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (lo, hi);
    let mut c = b - ratio * (b - a);
    let mut d = a + ratio * (b - a);
    let mut fc = eval(c, &mut best_sol);
    let mut fd = eval(d, &mut best_sol);
    let u_tol = math::ln_1p(opts.rel_tol);
    while b - a > u_tol {
        if fc <= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - ratio * (b - a);
            fc = eval(c, &mut best_sol);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + ratio * (b - a);
            fd = eval(d, &mut best_sol);
        }
    }
    // The grid point itself may still be the best (a flat or kinked V).
    if cands[best].1 < best_sol.v_tau {
        if let Ok(s) = search.solve(cands[best].0) {
            best_sol = s;
        }
    }

    Ok(finish(
        model,
        best_sol,
        &iv,
        search.solves,
        search.scan,
        iv.notes.clone(),
    ))
}

/// The controller at a given τ (which must be feasible), with the feasible interval around it
/// for the record: the design when τ is chosen by another criterion than V_τ.
pub fn at_tau(
    model: &DesignModel,
    weights: &Weights,
    opts: &MinimaxOptions,
    tau: f64,
) -> Result<MinimaxDesign, MinimaxError> {
    let prep = Prepared::new(model, weights)?;
    let mut search = Search::new(&prep, opts)?;
    let iv = search.interval()?;
    let sol = search.solve(tau).map_err(|e| MinimaxError::Infeasible {
        reason: format!("at τ = {tau:.4e}: {e}"),
    })?;
    let mut notes = iv.notes.clone();
    notes.push(format!(
        "τ = {tau:.4e} chosen by the caller, not by the least V_τ"
    ));
    Ok(finish(model, sol, &iv, search.solves, search.scan, notes))
}

/// The design record from the chosen solution.
fn finish(
    model: &DesignModel,
    s: TauSolution,
    iv: &Interval,
    solves: usize,
    scan: Vec<(f64, Option<f64>)>,
    mut notes: Vec<String>,
) -> MinimaxDesign {
    let n = model.a.nrows();
    let nc = s.ac.nrows();
    let mut cl = DMatrix::zeros(n + nc, n + nc);
    cl.view_mut((0, 0), (n, n)).copy_from(&model.a);
    cl.view_mut((0, n), (n, nc)).copy_from(&(&model.b1 * &s.cc));
    cl.view_mut((n, 0), (nc, n)).copy_from(&(&s.bc * &model.c2));
    cl.view_mut((n, n), (nc, nc)).copy_from(&s.ac);
    let closed_loop_abscissa = spectral_abscissa(&cl).unwrap_or(f64::NAN);
    if !(closed_loop_abscissa < 0.0) {
        notes.push(format!(
            "the design model in closed loop with the controller is not stable (spectral \
             abscissa {closed_loop_abscissa:+.3e})"
        ));
    }
    MinimaxDesign {
        tau_interval: (iv.lo.tau, iv.hi.tau),
        tau: s.tau,
        v_tau: s.v_tau,
        rho_xy: s.rho_xy,
        residuals: (s.x_residual, s.y_residual),
        x: s.x,
        y: s.y,
        k: s.k,
        l: s.l,
        ac: s.ac,
        bc: s.bc,
        cc: s.cc,
        closed_loop_abscissa,
        solves,
        scan,
        notes,
    }
}

/// The feasible interval with its (feasible) end solutions.
struct Interval {
    lo: TauSolution,
    hi: TauSolution,
    notes: Vec<String>,
}

/// State of one τ search: the prepared model, the solve count and the scan record.
struct Search<'a> {
    prep: &'a Prepared,
    opts: MinimaxOptions,
    solves: usize,
    scan: Vec<(f64, Option<f64>)>,
}

impl<'a> Search<'a> {
    fn new(prep: &'a Prepared, opts: &MinimaxOptions) -> Result<Self, MinimaxError> {
        let o = opts;
        if !(o.tau_min > 0.0 && o.tau_max > o.tau_min && o.tau_max.is_finite()) {
            return Err(MinimaxError::Options(format!(
                "need 0 < tau_min < tau_max < ∞, got [{}, {}]",
                o.tau_min, o.tau_max
            )));
        }
        if o.points < 2 {
            return Err(MinimaxError::Options(format!(
                "need at least 2 scan points, got {}",
                o.points
            )));
        }
        if !(o.rel_tol > 0.0 && o.rel_tol < 1.0) {
            return Err(MinimaxError::Options(format!(
                "need 0 < rel_tol < 1, got {}",
                o.rel_tol
            )));
        }
        Ok(Self {
            prep,
            opts: opts.clone(),
            solves: 0,
            scan: Vec::new(),
        })
    }

    fn solve(&mut self, tau: f64) -> Result<TauSolution, Infeasible> {
        self.solves += 1;
        self.prep.solve(tau)
    }

    /// Scan, pick the feasible piece, bisect its ends.
    fn interval(&mut self) -> Result<Interval, MinimaxError> {
        let o = self.opts.clone();
        let (l0, l1) = (math::ln(o.tau_min), math::ln(o.tau_max));
        let taus: Vec<f64> = (0..o.points)
            .map(|i| {
                if i + 1 == o.points {
                    o.tau_max
                } else {
                    math::exp(l0 + (l1 - l0) * i as f64 / (o.points - 1) as f64)
                }
            })
            .collect();
        let mut results: Vec<Result<TauSolution, Infeasible>> = Vec::with_capacity(taus.len());
        for &t in &taus {
            let r = self.solve(t);
            self.scan.push((t, r.as_ref().ok().map(|s| s.v_tau)));
            results.push(r);
        }

        // Contiguous feasible pieces (index ranges).
        let mut pieces: Vec<(usize, usize)> = Vec::new();
        for (i, r) in results.iter().enumerate() {
            if r.is_ok() {
                match pieces.last_mut() {
                    Some((_, end)) if *end + 1 == i => *end = i,
                    _ => pieces.push((i, i)),
                }
            }
        }
        if pieces.is_empty() {
            let (i, why) = results
                .iter()
                .enumerate()
                .filter_map(|(i, r)| r.as_ref().err().map(|e| (i, e)))
                .max_by(|(_, x), (_, y)| {
                    let (cx, cy) = (x.closeness(), y.closeness());
                    cx.0.cmp(&cy.0).then(cx.1.total_cmp(&cy.1))
                })
                .expect("points ≥ 2");
            return Err(MinimaxError::Infeasible {
                reason: format!(
                    "no τ in [{:.3e}, {:.3e}] ({} log-spaced points) is feasible; closest to \
                     feasibility at τ = {:.4e}: {why}",
                    o.tau_min, o.tau_max, o.points, taus[i]
                ),
            });
        }
        let mut notes = Vec::new();
        let v_at = |i: usize| results[i].as_ref().map_or(f64::INFINITY, |s| s.v_tau);
        let (start, end) = if pieces.len() == 1 {
            pieces[0]
        } else {
            let best = pieces
                .iter()
                .copied()
                .min_by(|p, q| {
                    let vp = (p.0..=p.1).map(v_at).fold(f64::INFINITY, f64::min);
                    let vq = (q.0..=q.1).map(v_at).fold(f64::INFINITY, f64::min);
                    vp.total_cmp(&vq)
                })
                .expect("non-empty");
            notes.push(format!(
                "the scan found {} disjoint feasible pieces of τ ({}); taking [{:.4e}, {:.4e}], \
                 which holds the least V_τ",
                pieces.len(),
                pieces
                    .iter()
                    .map(|(s, e)| format!("[{:.3e}, {:.3e}]", taus[*s], taus[*e]))
                    .collect::<Vec<_>>()
                    .join(", "),
                taus[best.0],
                taus[best.1]
            ));
            best
        };
        let take = |r: &mut Result<TauSolution, Infeasible>| {
            std::mem::replace(r, Err(Infeasible::InvalidTau(f64::NAN))).expect("feasible")
        };
        let inner_lo = take(&mut results[start]);
        let inner_hi = if end == start {
            inner_lo.clone()
        } else {
            take(&mut results[end])
        };
        let lo = if start == 0 {
            notes.push(format!(
                "the feasible set reaches tau_min = {:.3e}: the interval is clipped there",
                o.tau_min
            ));
            inner_lo
        } else {
            self.bisect(taus[start - 1], inner_lo)
        };
        let hi = if end + 1 == taus.len() {
            notes.push(format!(
                "the feasible set reaches tau_max = {:.3e}: the interval is clipped there",
                o.tau_max
            ));
            inner_hi
        } else {
            self.bisect(taus[end + 1], inner_hi)
        };
        Ok(Interval { lo, hi, notes })
    }

    /// Bisection in log τ between an infeasible τ and a feasible solution, down to rel_tol;
    /// returns the feasible end.
    fn bisect(&mut self, infeasible: f64, mut feasible: TauSolution) -> TauSolution {
        let stop = Stop::Width(math::ln_1p(self.opts.rel_tol));
        bisect(
            math::ln(infeasible),
            math::ln(feasible.tau),
            stop,
            |mid| match self.solve(math::exp(mid)) {
                Ok(s) => {
                    feasible = s;
                    true
                }
                Err(_) => false,
            },
        );
        feasible
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // A one-state plant with two uncertainty inputs, so that (26) and (27) are scalar quadratics
    // solved here in closed form (docs/model.md §P5.3–P5.5), independently of `care`:
    //   dx/dt = a·x + b1·u + [b21 b22]·ξ,  y = c2·x + [0 d]·ξ,  ζ = c1·x,  cost r·x² + g·u².
    const A: f64 = 0.5; // 1/s, open-loop unstable
    const B1: f64 = 1.0;
    const B21: f64 = 0.3;
    const B22: f64 = 0.2;
    const C1: f64 = 1.0;
    const C2: f64 = 1.0;
    const D: f64 = 0.1;
    const R: f64 = 1.0;
    const G: f64 = 1.0;

    fn m(r: usize, c: usize, v: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(r, c, v)
    }

    fn model() -> (DesignModel, Weights) {
        (
            DesignModel {
                a: m(1, 1, &[A]),
                b1: m(1, 1, &[B1]),
                b2: m(1, 2, &[B21, B22]),
                c1: m(1, 1, &[C1]),
                c2: m(1, 1, &[C2]),
                d2: m(1, 2, &[0.0, D]),
            },
            Weights {
                r: m(1, 1, &[R]),
                g: m(1, 1, &[G]),
            },
        )
    }

    /// The stabilising root of 2·f·Z + q − s·Z² = 0 (closed loop f − s·Z < 0).
    fn scalar_care(f: f64, s: f64, q: f64) -> Option<f64> {
        let disc = f * f + s * q;
        if disc < 0.0 {
            return None;
        }
        Some(if s == 0.0 {
            -q / (2.0 * f)
        } else {
            (f + disc.sqrt()) / s
        })
    }

    /// X, Y, V_τ, K, L, Ac of §P5 in closed form for the scalar model, or None if infeasible.
    fn closed_form(tau: f64) -> Option<[f64; 6]> {
        let gamma = D * D; // Γ = D2·D2ᵀ
        let r_tau = R + tau * C1 * C1;
        // (27): 2aX + R_τ − X²(b1²/g − |b2|²/τ) = 0.
        let x = scalar_care(A, B1 * B1 / G - (B21 * B21 + B22 * B22) / tau, r_tau)?;
        // (26): Ā = a − b2·D2ᵀ·Γ⁻¹·c2 = a − b22·d·c2/d²; B2(I − D2ᵀΓ⁻¹D2)B2ᵀ = b21².
        let a_bar = A - B22 * D * C2 / gamma;
        let y = scalar_care(a_bar, C2 * C2 / gamma - r_tau / tau, B21 * B21)?;
        if !(x > 0.0 && y > 0.0 && x * y < tau) {
            return None;
        }
        let p = y * C2 + B22 * D; // Y·C2ᵀ + B2·D2ᵀ
        let m_inv = 1.0 / (1.0 - y * x / tau);
        let v = 0.5 * (y * r_tau + p * p / gamma * x * m_inv); // (25)
        let k = -B1 * x / G;
        let l = m_inv * p / gamma;
        // (28): A + B1K − LC2 + (B2 − L·D2)·B2ᵀ·X/τ.
        let ac = A + B1 * k - l * C2 + (B21 * B21 + (B22 - l * D) * B22) * x / tau;
        Some([x, y, v, k, l, ac])
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-12)
    }

    #[test]
    fn one_tau_matches_the_closed_form() {
        let (md, w) = model();
        for tau in [0.5, 1.0, 10.0, 1e3] {
            let [x, y, v, k, l, ac] = closed_form(tau).expect("feasible");
            let s = solve_tau(&md, &w, tau).unwrap();
            for (name, got, want) in [
                ("X", s.x[0], x),
                ("Y", s.y[0], y),
                ("V", s.v_tau, v),
                ("K", s.k[0], k),
                ("L", s.l[0], l),
                ("Ac", s.ac[0], ac),
                ("Cc", s.cc[0], k),
                ("Bc", s.bc[0], l),
                ("rho", s.rho_xy, x * y),
                ("min eig X", s.x_min_eig, x),
                ("min eig Y", s.y_min_eig, y),
            ] {
                assert!(
                    close(got, want, 1e-9),
                    "τ = {tau}: {name} = {got}, closed form {want}"
                );
            }
            assert!(s.x_residual < 1e-9 && s.y_residual < 1e-9);
            // The X and Y closed loops, a − s·X and Ā − s_Y·Y, are stable.
            assert!(s.x_abscissa < 0.0 && s.y_abscissa < 0.0);
        }
        // τ below |b2|²·g/b1² = 0.13: no X > 0.
        assert!(closed_form(0.1).is_none());
        assert!(matches!(
            solve_tau(&md, &w, 0.1),
            Err(Infeasible::XRiccati(_) | Infeasible::XNotPositive { .. })
        ));
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                solve_tau(&md, &w, bad),
                Err(Infeasible::InvalidTau(_))
            ));
        }
    }

    /// The lower end of the feasible interval, where ρ(XY) reaches τ, by bisection on the
    /// closed form.
    fn tau_lo() -> f64 {
        let (mut lo, mut hi) = (0.13, 1.0);
        assert!(closed_form(lo).is_none() && closed_form(hi).is_some());
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if closed_form(mid).is_some() {
                hi = mid
            } else {
                lo = mid
            }
        }
        hi
    }

    #[test]
    fn the_interval_and_the_optimum_match_the_closed_form() {
        let (md, w) = model();
        let opts = MinimaxOptions::default();
        let (lo, hi) = feasible_interval(&md, &w, &opts).unwrap();
        assert!(
            close(lo, tau_lo(), 1e-5),
            "lower end {lo}, closed form {}",
            tau_lo()
        );
        // Feasible up to the end of the search range.
        assert!(close(hi, opts.tau_max, 1e-5), "upper end {hi}");
        // The least V_τ over a log grid of the closed form (2000 points over ~7 decades).
        let (mut best_tau, mut best_v) = (f64::NAN, f64::INFINITY);
        let (l0, l1) = (math::ln(tau_lo()), math::ln(opts.tau_max));
        for i in 0..=2000 {
            let t = math::exp(l0 + (l1 - l0) * i as f64 / 2000.0);
            if let Some(c) = closed_form(t)
                && c[2] < best_v
            {
                (best_tau, best_v) = (t, c[2]);
            }
        }
        let d = optimise(&md, &w, &opts).unwrap();
        assert!(
            d.v_tau <= best_v * (1.0 + 1e-9),
            "V = {} above the grid's {best_v}",
            d.v_tau
        );
        assert!(
            close(d.v_tau, best_v, 1e-3),
            "V = {}, grid {best_v}",
            d.v_tau
        );
        assert!(
            close(d.tau, best_tau, 0.05),
            "τ = {}, grid {best_tau}",
            d.tau
        );
        let [x, _, v, k, l, ac] = closed_form(d.tau).unwrap();
        assert!(close(d.v_tau, v, 1e-9) && close(d.x[0], x, 1e-9));
        assert!(close(d.k[0], k, 1e-9) && close(d.l[0], l, 1e-9) && close(d.ac[0], ac, 1e-9));
        assert_eq!(d.tau_interval, (lo, hi));
        // The design at a τ chosen by the caller is the closed form there.
        let at = at_tau(&md, &w, &opts, 1.0).unwrap();
        assert!(close(at.v_tau, closed_form(1.0).unwrap()[2], 1e-9));
        assert!(at_tau(&md, &w, &opts, 0.1).is_err());
    }

    /// X > 0 and Y > 0 of (27) and (26) with the disturbance terms at t2 = τ·γ² (the H∞ level
    /// γ of [`Problem::holds_at_level`]), the weights at τ, in closed form.
    fn halves_at_level(tau: f64, gamma_level: f64) -> (Option<f64>, Option<f64>, f64) {
        let t2 = tau * gamma_level * gamma_level;
        let r_tau = R + tau * C1 * C1;
        let x = scalar_care(A, B1 * B1 / G - (B21 * B21 + B22 * B22) / t2, r_tau);
        let a_bar = A - B22 * D * C2 / (D * D);
        let y = scalar_care(a_bar, C2 * C2 / (D * D) - r_tau / t2, B21 * B21);
        (x.filter(|&x| x > 0.0), y.filter(|&y| y > 0.0), t2)
    }

    #[test]
    fn the_conditions_at_a_level_match_the_closed_form() {
        let (md, w) = model();
        let p = Problem::new(&md, &w).unwrap();
        let mut seen = [0usize; 3];
        for tau in [0.05, 0.2, 0.5, 1.0, 10.0] {
            for level in [0.3, 0.8, 1.0, 2.0] {
                let (x, y, t2) = halves_at_level(tau, level);
                assert_eq!(
                    p.part_holds_at_level(Part::X, tau, level),
                    x.is_some(),
                    "X τ {tau} γ {level}"
                );
                assert_eq!(
                    p.part_holds_at_level(Part::Y, tau, level),
                    y.is_some(),
                    "Y τ {tau} γ {level}"
                );
                let all = matches!((x, y), (Some(x), Some(y)) if x * y < t2);
                assert_eq!(
                    p.holds_at_level(tau, level).is_ok(),
                    all,
                    "τ {tau} γ {level}"
                );
                seen[0] += x.is_none() as usize;
                seen[1] += y.is_none() as usize;
                seen[2] += all as usize;
            }
            // γ = 1: the paper's conditions, each on its own.
            let (x, y, _) = halves_at_level(tau, 1.0);
            let c = p.conditions(tau);
            assert_eq!((c.x, c.y), (x.is_some(), y.is_some()), "τ {tau}");
            match (x, y) {
                (Some(x), Some(y)) => {
                    let r = c.rho_over_tau.unwrap();
                    assert!(close(r, x * y / tau, 1e-9), "τ {tau}: {r}");
                }
                _ => assert_eq!(c.rho_over_tau, None),
            }
        }
        // Each way of failing, and success, occurred.
        assert!(seen.iter().all(|&n| n > 0), "{seen:?}");
        assert!(
            !p.part_holds_at_level(Part::X, 0.0, 1.0) && !p.part_holds_at_level(Part::Y, -1.0, 1.0)
        );
    }
}
