//! Modal analysis of a real state matrix (the plant's linearisation): eigenvalues, frequency,
//! damping, right and left eigenvectors (faer's general non-symmetric eigendecomposition) and
//! normalised participation factors; the two critical modes of the paper's Table 1
//! (docs/model.md §P3) found in the project's plant, side by side with the paper's.
//!
//! # Definitions
//! - eigenvalue λ = re + j·im (1/s); `freq_hz` = |im|/2π; damping ratio ζ = −re/|λ| (a real mode
//!   has ζ = −sign(re); λ = 0 exactly gives ζ = 1, the limit from the stable side — it is not
//!   oscillatory);
//! - right eigenvector v (A·v = λ·v, unit 2-norm), left eigenvector w (w·A = λ·w, a row), scaled so
//!   that w·v = 1;
//! - participation of state k in mode i: p_ki = |v_ki·w_ik|, normalised by its largest value over k
//!   (the top participant has factor 1; docs/model.md §D8 and the paper's Table 1 use this form);
//! - complex-conjugate pairs are reported once (im > 0) unless asked for all ([`all_modes`]); modes
//!   are sorted by real part, largest (least stable) first.
//!
//! # State names
//! As [`Plant::state_names`]: `G<n>.delta`, `G<n>.omega`, `G<n>.Eqp` (E'q), `G<n>.Vtr`, PSS and
//! exciter states, and the motors in dq form, `IM<bus>.Edp` (E'd = the paper's E'dr), `IM<bus>.Eqp`
//! (E'q = E'qr), `IM<bus>.slip`. The paper's IM4 is the motor at G4's terminal bus (bus 33).
//!
//! # The zero pair
//! With constant mechanical power and D = 0 the plant has a double zero eigenvalue (every rotor
//! angle shifted together, every speed shifted together: a Jordan block), which the
//! finite-difference Jacobian splits into two eigenvalues of order √(its error): ±j1.3·10⁻⁵ on
//! `ne39-pai`, ±j3·10⁻⁴ on `ne39-paper` (`none`). Its right eigenvector is the common angle shift
//! (every δ equal, every motor's E'd, E'q rotated with it); being (nearly) defective, its left
//! eigenvector is huge (|w| ≈ 3·10⁵ on `ne39-paper`) and its participation factors mean nothing
//! (on `ne39-paper` they point at the motors' E'd, E'q). The modes are reported as computed; the
//! selections of the paper comparison skip every eigenvalue with |λ| below
//! [`ModalOptions::zero_tolerance`] (default 10⁻²).
//!
//! # Measured (configuration `none`; `gridfmu modes`)
//! | case | rightmost non-zero | G2's mode (Table 1's) | G4's E'q mode |
//! |---|---|---|---|
//! | `ne39-pai` | −0.1002 (PSS washouts, to −0.1010) | −0.19705 ± j7.45235, ζ 0.0264: Δδ2 1, Δω2 1, Δδ3 0.23, Δω3 0.21 | −0.650 (real) |
//! | `ne39-paper` | **+0.2425 ± j7.0448** (ζ −0.034): G2's mode, Δδ2 1, Δω2 1, ΔE'q2 0.17, Δδ3 0.16, Δω3 0.14 | the same | −0.602 ± j0.119, ΔE'q4 1, Δω1 0.45; IM33's E'q 0.00, E'd 0.01 |
//!
//! No positive real mode on either case (the paper's +0.45); the Jacobian's estimated relative
//! error is 9·10⁻¹² (`ne39-pai`) and 3·10⁻¹⁰ (`ne39-paper`).

use crate::numeric::math;
use std::f64::consts::PI;

use faer::complex::Complex;
use nalgebra::DMatrix;
use serde::Serialize;
use thiserror::Error;

use super::case::{Case, CaseError};
use super::grid::{Grid, GridError};
use super::plant::config::{Configuration, StudyGenerators};
use super::plant::{Plant, PlantConfig, PlantError};

/// A complex number (num-complex, shared by nalgebra and faer).
pub type C64 = Complex<f64>;

/// Errors of the modal analysis.
#[derive(Debug, Error)]
pub enum ModalError {
    /// The matrix has a NaN or infinite entry.
    #[error("the state matrix has a non-finite entry at ({row}, {col})")]
    NonFinite {
        /// Row.
        row: usize,
        /// Column.
        col: usize,
    },
    /// The matrix is not square, or the state names do not match it.
    #[error("dimension mismatch: {0}")]
    Dimension(String),
    /// The eigenvalue iteration did not converge.
    #[error("the eigendecomposition failed: {0}")]
    Eigen(String),
    /// The case could not be loaded.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The plant could not be built or linearised.
    #[error(transparent)]
    Plant(#[from] PlantError),
    /// An imported grid could not be linearised (boxed: it is large).
    #[error(transparent)]
    Grid(Box<GridError>),
}

impl From<GridError> for ModalError {
    fn from(e: GridError) -> Self {
        Self::Grid(Box::new(e))
    }
}

/// One participant of a mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Participant {
    /// State name.
    pub state: String,
    /// Normalised participation factor (largest of the mode = 1).
    pub factor: f64,
}

/// How far each rotor angle of a common angle shift may be from the angles' mean, relative to it
/// (the zero pair's agree to 10⁻⁹; a slow real mode of `baseline` on `ne39-paper` at −0.43 1/s
/// moves them together to within 2 %, and is not it).
pub const COMMON_SHIFT: f64 = 1e-3;

/// One mode of the state matrix.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Real part of the eigenvalue (1/s).
    pub re: f64,
    /// Imaginary part (rad/s).
    pub im: f64,
    /// |im|/2π (Hz).
    pub freq_hz: f64,
    /// Damping ratio ζ = −re/|λ|.
    pub damping: f64,
    /// The largest participation factors, largest first.
    pub participation: Vec<Participant>,
    /// Right eigenvector (A·v = λ·v, unit 2-norm); not serialised.
    #[serde(skip)]
    pub right: Vec<C64>,
    /// Left eigenvector (w·A = λ·w, w·v = 1); not serialised.
    #[serde(skip)]
    pub left: Vec<C64>,
}

impl Mode {
    /// The eigenvalue.
    pub fn eigenvalue(&self) -> C64 {
        C64::new(self.re, self.im)
    }

    /// |λ| (1/s).
    pub fn magnitude(&self) -> f64 {
        math::hypot(self.re, self.im)
    }

    /// Whether the mode is oscillatory (a complex pair).
    pub fn is_oscillatory(&self) -> bool {
        self.im != 0.0
    }

    /// The right eigenvector's largest entries, normalised to the largest (magnitude 1), largest
    /// first: what a mode's shape is where its participation factors mean nothing (the
    /// near-defective zero pair, module doc).
    pub fn shape(&self, names: &[String], top: usize) -> Vec<Participant> {
        let big = self.right.iter().map(math::abs).fold(0.0, f64::max);
        if big == 0.0 {
            return Vec::new();
        }
        let mut entries: Vec<Participant> = self
            .right
            .iter()
            .zip(names)
            .map(|(v, n)| Participant {
                state: n.clone(),
                factor: math::abs(v) / big,
            })
            .collect();
        entries.sort_by(|a, b| b.factor.total_cmp(&a.factor));
        entries.truncate(top);
        entries
    }

    /// Whether the right eigenvector is the common angle shift of the structural zero pair: every
    /// generator's rotor angle moves by the same amount, in phase (within `COMMON_SHIFT` of their
    /// mean), and the angles carry at least a tenth of the largest entry.
    pub fn is_common_angle_shift(&self, names: &[String]) -> bool {
        let deltas: Vec<C64> = self
            .right
            .iter()
            .zip(names)
            .filter(|(_, n)| n.starts_with('G') && n.ends_with(".delta"))
            .map(|(v, _)| *v)
            .collect();
        if deltas.len() < 2 {
            return false;
        }
        let mean = deltas.iter().sum::<C64>() / deltas.len() as f64;
        let big = self.right.iter().map(math::abs).fold(0.0, f64::max);
        math::abs(mean) >= 0.1 * big
            && deltas
                .iter()
                .all(|d| math::abs(d - mean) <= COMMON_SHIFT * math::abs(mean))
    }

    /// The normalised participation factor of state `k` (from the eigenvectors; None if out of
    /// range or the mode carries no eigenvectors).
    pub fn participation_of(&self, k: usize) -> Option<f64> {
        if k >= self.right.len() || self.left.len() != self.right.len() {
            return None;
        }
        let max = self
            .right
            .iter()
            .zip(&self.left)
            .map(|(v, w)| math::abs(v * w))
            .fold(0.0, f64::max);
        let p = math::abs(self.right[k] * self.left[k]);
        Some(if max > 0.0 { p / max } else { p })
    }

    /// The participation factor of `state` among the listed participants.
    pub fn factor_of(&self, state: &str) -> Option<f64> {
        self.participation
            .iter()
            .find(|p| p.state == state)
            .map(|p| p.factor)
    }
}

/// The eigendecomposition of a real matrix.
#[derive(Debug, Clone)]
pub struct EigenDecomposition {
    /// Eigenvalues, in faer's order (a complex pair as two consecutive entries, im > 0 first).
    pub values: Vec<C64>,
    /// Right eigenvectors as columns, unit 2-norm.
    pub right: nalgebra::DMatrix<C64>,
    /// Left eigenvectors as rows, scaled so that `left.row(i) · right.column(i) = 1`.
    pub left: nalgebra::DMatrix<C64>,
}

/// Damping ratio of an eigenvalue: −re/|λ|, 1 for λ = 0.
pub fn damping_ratio(re: f64, im: f64) -> f64 {
    let m = math::hypot(re, im);
    if m == 0.0 { 1.0 } else { -re / m }
}

fn check_matrix(a: &DMatrix<f64>) -> Result<(), ModalError> {
    if a.nrows() != a.ncols() {
        return Err(ModalError::Dimension(format!(
            "the state matrix is {}×{}, not square",
            a.nrows(),
            a.ncols()
        )));
    }
    for c in 0..a.ncols() {
        for r in 0..a.nrows() {
            if !a[(r, c)].is_finite() {
                return Err(ModalError::NonFinite { row: r, col: c });
            }
        }
    }
    Ok(())
}

/// The general (non-symmetric) eigendecomposition of `a` with right and left eigenvectors, by
/// faer (Hessenberg reduction, real Schur form by multishift QR, eigenvectors from the Schur form).
pub fn eigen(a: &DMatrix<f64>) -> Result<EigenDecomposition, ModalError> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{self, ComputeEigenvectors};

    check_matrix(a)?;
    let n = a.nrows();
    if n == 0 {
        return Ok(EigenDecomposition {
            values: Vec::new(),
            right: nalgebra::DMatrix::zeros(0, 0),
            left: nalgebra::DMatrix::zeros(0, 0),
        });
    }
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut ul = faer::Mat::<f64>::zeros(n, n);
    let mut ur = faer::Mat::<f64>::zeros(n, n);
    let par = faer::Par::Seq;
    evd::evd_real(
        m.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        Some(ul.as_mut()),
        Some(ur.as_mut()),
        par,
        MemStack::new(&mut MemBuffer::new(evd::evd_scratch::<f64>(
            n,
            ComputeEigenvectors::Yes,
            ComputeEigenvectors::Yes,
            par,
            Default::default(),
        ))),
        Default::default(),
    )
    .map_err(|e| ModalError::Eigen(format!("{e:?}")))?;

    let mut values = vec![C64::new(0.0, 0.0); n];
    let mut right = nalgebra::DMatrix::<C64>::zeros(n, n);
    // faer's (LAPACK's) left eigenvectors u satisfy uᴴ·A = λ·uᴴ: the row w = uᴴ.
    let mut left = nalgebra::DMatrix::<C64>::zeros(n, n);
    let mut j = 0;
    while j < n {
        let (re, im) = (s_re[j], s_im[j]);
        if im == 0.0 || j + 1 == n {
            values[j] = C64::new(re, 0.0);
            for i in 0..n {
                right[(i, j)] = C64::new(ur[(i, j)], 0.0);
                left[(j, i)] = C64::new(ul[(i, j)], 0.0);
            }
            j += 1;
        } else {
            // A pair: columns j, j+1 hold the real and imaginary parts of the vector of re + j|im|
            // (faer stores the one with positive imaginary part first).
            values[j] = C64::new(re, im);
            values[j + 1] = C64::new(re, -im);
            for i in 0..n {
                let v = C64::new(ur[(i, j)], ur[(i, j + 1)]);
                right[(i, j)] = v;
                right[(i, j + 1)] = v.conj();
                let u = C64::new(ul[(i, j)], ul[(i, j + 1)]);
                left[(j, i)] = u.conj();
                left[(j + 1, i)] = u;
            }
            j += 2;
        }
    }
    for i in 0..n {
        let norm = right
            .column(i)
            .iter()
            .map(|z| z.norm_sqr())
            .sum::<f64>()
            .sqrt();
        if norm > 0.0 {
            right.column_mut(i).iter_mut().for_each(|z| *z /= norm);
        }
        let wv: C64 = (0..n).map(|k| left[(i, k)] * right[(k, i)]).sum();
        if math::abs(wv) > 0.0 {
            left.row_mut(i).iter_mut().for_each(|z| *z /= wv);
        }
    }
    Ok(EigenDecomposition {
        values,
        right,
        left,
    })
}

/// Normalised participation factors of mode `i` of a decomposition, one per state.
pub fn participation_factors(d: &EigenDecomposition, i: usize) -> Vec<f64> {
    let n = d.values.len();
    let p: Vec<f64> = (0..n)
        .map(|k| math::abs(d.right[(k, i)] * d.left[(i, k)]))
        .collect();
    let max = p.iter().copied().fold(0.0, f64::max);
    if max > 0.0 {
        p.into_iter().map(|x| x / max).collect()
    } else {
        p
    }
}

fn modes_impl(
    a: &DMatrix<f64>,
    names: &[String],
    top: usize,
    conjugates: bool,
) -> Result<Vec<Mode>, ModalError> {
    check_matrix(a)?;
    if names.len() != a.nrows() {
        return Err(ModalError::Dimension(format!(
            "{} state names for a {}×{} matrix",
            names.len(),
            a.nrows(),
            a.ncols()
        )));
    }
    let d = eigen(a)?;
    let n = d.values.len();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let lambda = d.values[i];
        if lambda.im < 0.0 && !conjugates {
            continue;
        }
        let p = participation_factors(&d, i);
        let mut idx: Vec<usize> = (0..n).collect();
        idx.sort_by(|&x, &y| p[y].total_cmp(&p[x]).then(x.cmp(&y)));
        let participation = idx
            .iter()
            .take(top)
            .map(|&k| Participant {
                state: names[k].clone(),
                factor: p[k],
            })
            .collect();
        out.push(Mode {
            re: lambda.re,
            im: lambda.im,
            freq_hz: lambda.im.abs() / (2.0 * PI),
            damping: damping_ratio(lambda.re, lambda.im),
            participation,
            right: d.right.column(i).iter().copied().collect(),
            left: d.left.row(i).iter().copied().collect(),
        });
    }
    out.sort_by(|x, y| y.re.total_cmp(&x.re).then(y.im.total_cmp(&x.im)));
    Ok(out)
}

/// The modes of the real state matrix `a` (states named `names`), each complex pair once
/// (im > 0), sorted by real part, largest first, with the `top` largest participation factors.
pub fn modes(a: &DMatrix<f64>, names: &[String], top: usize) -> Result<Vec<Mode>, ModalError> {
    modes_impl(a, names, top, false)
}

/// As [`modes`], but every eigenvalue: both members of each complex pair.
pub fn all_modes(a: &DMatrix<f64>, names: &[String], top: usize) -> Result<Vec<Mode>, ModalError> {
    modes_impl(a, names, top, true)
}

/// The least-damped oscillatory mode (im > 0, |λ| ≥ `zero_tolerance`) with generator
/// `generator`'s speed or angle (`G<n>.omega`, `G<n>.delta`) among its listed participants.
pub fn least_damped_of_generator(
    modes: &[Mode],
    generator: u32,
    zero_tolerance: f64,
) -> Option<&Mode> {
    let omega = format!("G{generator}.omega");
    let delta = format!("G{generator}.delta");
    modes
        .iter()
        .filter(|m| m.im > 0.0 && m.magnitude() >= zero_tolerance)
        .filter(|m| m.factor_of(&omega).is_some() || m.factor_of(&delta).is_some())
        .min_by(|a, b| a.damping.total_cmp(&b.damping))
}

/// The rightmost real mode (im = 0) with |λ| ≥ `zero_tolerance`.
pub fn rightmost_real(modes: &[Mode], zero_tolerance: f64) -> Option<&Mode> {
    modes
        .iter()
        .filter(|m| m.im == 0.0 && m.magnitude() >= zero_tolerance)
        .max_by(|a, b| a.re.total_cmp(&b.re))
}

/// The rightmost mode (real or oscillatory) with |λ| ≥ `zero_tolerance`.
pub fn rightmost(modes: &[Mode], zero_tolerance: f64) -> Option<&Mode> {
    modes
        .iter()
        .filter(|m| m.magnitude() >= zero_tolerance)
        .max_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)))
}

/// The accuracy of the finite-difference Jacobian: [`Plant::linearise`] at `eps` against
/// `10·eps` (central differences: the truncation error grows as eps², rounding as 1/eps, so the
/// difference bounds the error of the coarser one and, where truncation dominates, overstates the
/// finer one's).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JacobianError {
    /// The relative perturbation of the reported Jacobian.
    pub eps: f64,
    /// max |J(eps) − J(10·eps)| over the entries.
    pub max_abs_difference: f64,
    /// ‖J(eps)‖ (Frobenius).
    pub norm: f64,
    /// `max_abs_difference / norm`.
    pub relative: f64,
}

/// Estimate the error of `plant.linearise(eps)` by comparing it with `linearise(10·eps)`.
pub fn jacobian_error_estimate(plant: &mut Plant, eps: f64) -> Result<JacobianError, ModalError> {
    let a = plant.linearise(eps)?;
    let b = plant.linearise(10.0 * eps)?;
    Ok(jacobian_error_between(&a, &b, eps))
}

fn jacobian_error_between(a: &DMatrix<f64>, b: &DMatrix<f64>, eps: f64) -> JacobianError {
    let max_abs_difference = (a - b).amax();
    let norm = a.norm();
    JacobianError {
        eps,
        max_abs_difference,
        norm,
        relative: if norm > 0.0 {
            max_abs_difference / norm
        } else {
            0.0
        },
    }
}

/// A participant as the paper names it, with the project's state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PaperParticipant {
    /// The paper's name (Table 1).
    pub paper: String,
    /// The project's state name.
    pub state: String,
    /// The paper's normalised factor.
    pub factor: f64,
    /// The project's normalised factor of that state in the compared mode (None: no such state).
    pub project_factor: Option<f64>,
}

/// One of the paper's critical modes beside the project's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalMode {
    /// How the project's mode is chosen.
    pub selection: String,
    /// The paper's eigenvalue (real, imaginary part) and damping ratio.
    pub paper_re: f64,
    /// Imaginary part (rad/s), ≥ 0.
    pub paper_im: f64,
    /// Damping ratio.
    pub paper_damping: f64,
    /// The paper's largest participants (Table 1).
    pub paper_participation: Vec<PaperParticipant>,
    /// The project's mode so chosen.
    pub project: Option<Mode>,
}

/// The paper's two critical modes (docs/model.md §P3, Table 1) beside the project's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PaperComparison {
    /// Eigenvalues with |λ| below this are skipped (the zero pair, see the module docs).
    pub zero_tolerance: f64,
    /// −0.0091 ± j3.1 vs the least-damped oscillatory mode with G2's speed or angle among its
    /// top participants.
    pub electromechanical: CriticalMode,
    /// +0.45 vs the rightmost real mode.
    pub real: CriticalMode,
    /// +0.45 vs the rightmost mode (real or not) whose largest participant is one of the paper's
    /// (G4's E'q, the rotor emfs of G4's terminal motor): the project's counterpart of the
    /// paper's mode, where it is not the rightmost real one.
    pub real_g4: CriticalMode,
    /// The rightmost mode overall.
    pub rightmost: Option<Mode>,
}

/// The paper's electromechanical mode (docs/model.md §P3).
pub const PAPER_ELECTROMECHANICAL: (f64, f64, f64) = (-0.0091, 3.1, 0.0029);
/// The paper's unstable real mode (docs/model.md §P3).
pub const PAPER_REAL: f64 = 0.45;

/// The paper comparison of `modes` (of a matrix whose states are `names`, as
/// [`Plant::state_names`]); the paper's G2 and G4 are the study's generators `gens`, `g4_bus` is
/// the bus of G4 (its terminal motor is the paper's IM4).
pub fn paper_comparison(
    modes: &[Mode],
    names: &[String],
    gens: StudyGenerators,
    g4_bus: Option<u32>,
    zero_tolerance: f64,
) -> PaperComparison {
    let (g_pss, g_vc) = (gens.pss, gens.vc);
    let em = least_damped_of_generator(modes, g_pss, zero_tolerance).cloned();
    let real = rightmost_real(modes, zero_tolerance).cloned();
    let pp = |mode: &Option<Mode>, paper: &str, state: String, factor: f64| PaperParticipant {
        paper: paper.to_string(),
        project_factor: mode.as_ref().and_then(|m| {
            let k = names.iter().position(|n| *n == state)?;
            m.participation_of(k)
        }),
        state,
        factor,
    };
    let im4 = |s: &str| match g4_bus {
        Some(b) => format!("IM{b}.{s}"),
        None => format!("IM(G{g_vc}).{s}"),
    };
    let g4_states = [format!("G{g_vc}.Eqp"), im4("Eqp"), im4("Edp")];
    let g4 = modes
        .iter()
        .filter(|m| m.magnitude() >= zero_tolerance)
        .filter(|m| {
            m.participation
                .first()
                .is_some_and(|p| g4_states.contains(&p.state))
        })
        .max_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)))
        .cloned();
    let real_participants = |mode: &Option<Mode>| {
        vec![
            pp(mode, "ΔE'q4", format!("G{g_vc}.Eqp"), 1.0),
            pp(mode, "ΔE'qr4", im4("Eqp"), 0.78),
            pp(mode, "ΔE'dr4", im4("Edp"), 0.71),
        ]
    };
    let (re, im, z) = PAPER_ELECTROMECHANICAL;
    PaperComparison {
        zero_tolerance,
        electromechanical: CriticalMode {
            selection: format!(
                "least-damped oscillatory mode with G{g_pss}.omega or G{g_pss}.delta among its top participants (|λ| ≥ {zero_tolerance})"
            ),
            paper_re: re,
            paper_im: im,
            paper_damping: z,
            paper_participation: vec![
                pp(&em, "Δω2", format!("G{g_pss}.omega"), 1.0),
                pp(&em, "Δδ2", format!("G{g_pss}.delta"), 0.99),
                pp(&em, "Δω3", "G3.omega".into(), 0.26),
            ],
            project: em,
        },
        real: CriticalMode {
            selection: format!("rightmost real mode (|λ| ≥ {zero_tolerance})"),
            paper_re: PAPER_REAL,
            paper_im: 0.0,
            paper_damping: -1.0,
            paper_participation: real_participants(&real),
            project: real,
        },
        real_g4: CriticalMode {
            selection: format!(
                "rightmost mode whose largest participant is {} (|λ| ≥ {zero_tolerance})",
                g4_states.join(", ")
            ),
            paper_re: PAPER_REAL,
            paper_im: 0.0,
            paper_damping: -1.0,
            paper_participation: real_participants(&g4),
            project: g4,
        },
        rightmost: rightmost(modes, zero_tolerance).cloned(),
    }
}

/// Options of [`analyse`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalOptions {
    /// Relative perturbation of the finite-difference Jacobian.
    pub eps: f64,
    /// Participants listed per mode.
    pub top: usize,
    /// Both members of each complex pair (default: once, im > 0).
    pub conjugates: bool,
    /// Eigenvalues with |λ| below this are left out of the paper comparison's selections.
    pub zero_tolerance: f64,
}

impl Default for ModalOptions {
    fn default() -> Self {
        Self {
            eps: 1e-6,
            top: 5,
            conjugates: false,
            zero_tolerance: 1e-2,
        }
    }
}

/// The modal analysis of a case in a configuration (what `gridfmu modes` prints).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalReport {
    /// The case's name.
    pub case: String,
    /// The configuration's name.
    pub configuration: String,
    /// Number of states.
    pub states: usize,
    /// The Jacobian's accuracy estimate.
    pub jacobian_error: JacobianError,
    /// Every mode.
    pub modes: Vec<Mode>,
    /// The paper's critical modes beside the project's.
    pub paper_comparison: PaperComparison,
    /// The state names, in the order of the eigenvectors' entries.
    pub state_names: Vec<String>,
}

/// Build the plant of `case` in `configuration` (as `gridfmu simulate` does:
/// `PlantConfig::new(configuration)`), linearise it at the operating point and analyse it.
pub fn analyse(
    case: &Case,
    configuration: Configuration,
    options: &ModalOptions,
) -> Result<ModalReport, ModalError> {
    let mut plant = Plant::new(case, &PlantConfig::new(configuration))?;
    analyse_plant(&mut plant, options)
}

/// As [`analyse`], for a built plant (linearised at its current state and inputs).
pub fn analyse_plant(plant: &mut Plant, options: &ModalOptions) -> Result<ModalReport, ModalError> {
    let a = plant.linearise(options.eps)?;
    let b = plant.linearise(10.0 * options.eps)?;
    let jacobian_error = jacobian_error_between(&a, &b, options.eps);
    let names = plant.linear_state_names();
    let modes = modes_impl(&a, &names, options.top, options.conjugates)?;
    let gens = plant.config().study_generators();
    let g4_bus = plant
        .case()
        .machines
        .iter()
        .find(|m| m.generator == gens.vc)
        .map(|m| m.bus);
    let paper_comparison = paper_comparison(&modes, &names, gens, g4_bus, options.zero_tolerance);
    Ok(ModalReport {
        case: plant.case().name.clone(),
        configuration: plant.config().configuration.name().to_string(),
        states: names.len(),
        jacobian_error,
        modes,
        paper_comparison,
        state_names: names,
    })
}

/// The modal analysis of an imported grid (what `gridfmu modes --case FILE.raw --dyr FILE.dyr`
/// prints): every mode of its state matrix at the power-flow operating point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridModalReport {
    /// The case's name.
    pub case: String,
    /// Number of states.
    pub states: usize,
    /// The Jacobian's accuracy estimate (central differences at eps against 10·eps).
    pub jacobian_error: JacobianError,
    /// Every mode, least stable first.
    pub modes: Vec<Mode>,
    /// Eigenvalues with |λ| below this are the structural zeros (labelled by their right
    /// eigenvector, not their participation).
    pub zero_tolerance: f64,
    /// Controller states at a non-windup limit at the operating point (linearised on the free
    /// side: the limit counts as inactive, [`super::grid::state_matrix`]).
    pub held_at_limits: Vec<String>,
    /// The state names, in the order of the eigenvectors' entries.
    pub state_names: Vec<String>,
}

/// Linearise an imported grid at its operating point ([`super::grid::state_matrix`]) and analyse it.
pub fn analyse_grid(grid: &Grid, options: &ModalOptions) -> Result<GridModalReport, ModalError> {
    let a = super::grid::state_matrix(grid, options.eps)?;
    let b = super::grid::state_matrix(grid, 10.0 * options.eps)?;
    let jacobian_error = jacobian_error_between(&a, &b, options.eps);
    let names = grid.state_names.clone();
    let modes = modes_impl(&a, &names, options.top, options.conjugates)?;
    Ok(GridModalReport {
        case: grid.case.name.clone(),
        states: names.len(),
        jacobian_error,
        modes,
        zero_tolerance: options.zero_tolerance,
        held_at_limits: super::grid::states_at_limits(grid, options.eps)
            .into_iter()
            .map(|(i, _)| names[i].clone())
            .collect(),
        state_names: names,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_two_by_two_oscillator() {
        // ẍ + 2ζω ẋ + ω² x = 0 with ω = 3, ζ = 0.1.
        let (w, z) = (3.0, 0.1);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
        let names = vec!["x".to_string(), "v".to_string()];
        let m = modes(&a, &names, 2).unwrap();
        assert_eq!(m.len(), 1);
        assert!((m[0].damping - z).abs() < 1e-12);
        assert!((m[0].magnitude() - w).abs() < 1e-12);
        assert!(m[0].im > 0.0);
        assert_eq!(all_modes(&a, &names, 2).unwrap().len(), 2);
    }

    #[test]
    fn errors() {
        let names = vec!["a".to_string()];
        let a = DMatrix::from_element(1, 1, f64::NAN);
        assert!(matches!(
            modes(&a, &names, 1),
            Err(ModalError::NonFinite { row: 0, col: 0 })
        ));
        let a = DMatrix::zeros(2, 2);
        assert!(matches!(
            modes(&a, &names, 1),
            Err(ModalError::Dimension(_))
        ));
        let a = DMatrix::zeros(2, 3);
        assert!(matches!(eigen(&a), Err(ModalError::Dimension(_))));
        assert_eq!(damping_ratio(0.0, 0.0), 1.0);
        assert_eq!(damping_ratio(0.5, 0.0), -1.0);
    }
}
