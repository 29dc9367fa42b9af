//! Uncertainty descriptions of the design model: how the nonlinear remainder ξ = B2⁺·r(x) is
//! bounded by integral quadratic constraints (IQCs), and the multipliers that weigh them.
//!
//! The paper (eqs 19–22) uses **one** IQC, ‖ξ‖ ≤ ‖C1·Δx‖ with C1 = √α·C̃1 and α = ‖W‖₂² (the
//! matrix reading of [`super::remainder`]). A description generalises it along three axes:
//!
//! - **grouping**: one IQC for all of ξ (`one`, the paper's), one per row of B2 (`rows`), or
//!   named groups; each channel s has its own IQC `‖ξ_s‖² ≤ α_s·Δxᵀ C̃1ᵀ diag(D_s) C̃1 Δx` and its
//!   own multiplier (structured uncertainty: Petersen, Ugrinovskii and Savkin, *Robust Control
//!   Design Using H∞ Methods*, Springer 2000, where each IQC of a structured uncertainty gets its
//!   own scaling parameter in the Riccati equations);
//! - **reading**: α_s from the entrywise bound W (`matrix`), or the least α_s with the inequality
//!   pointwise over Ω (`gain`);
//! - **shape**: D_s = 1 (`uniform`), or weighted by how much each state enters the channel's rows
//!   (`weighted`: D_s,j ∝ Σ_{p∈s} (Σ_k W_pk)·W_pj, which is what Cauchy–Schwarz on
//!   |ξ_p| ≤ Σ_j W_pj·|Δx_j| gives: ξ_p² ≤ (Σ_k W_pk)·Σ_j W_pj·Δx_j²).
//!
//! **Multipliers.** With τ_s the multiplier of channel s and T = diag(τ_s) on the rows of ξ, the
//! S-procedure turns the IQCs into Σ_s τ_s(‖ζ_s‖² − ‖ξ_s‖²) ≥ 0, and the Riccati equations are
//! those of the paper for the model scaled by θ = T/τ_ref: B2 → B2·Θ^{−1/2}, D2 → D2·Θ^{−1/2},
//! C1 → stacked √θ_s·C1_s, at τ = τ_ref. The reference channel is the one that carries the
//! measurement noise (the rows where B2 is 0 and D2 is not: D2 = d·e1ᵀ), so D2 is left as it is,
//! and with one channel the design is exactly the paper's. The controller (28)–(29) of the scaled
//! model is the structured controller: its worst-case estimate (B2 − L·D2)·T⁻¹·B2ᵀX·x̂ weighs
//! each channel by its own multiplier.
//!
//! **Choosing the multipliers.** For fixed (τ, θ) the conditions at the H∞ level γ
//! ([`Problem::holds_at_level`]) hold for every γ above a least γ*(τ, θ), found by bisection in
//! log γ; a controller exists iff γ* < 1 for some multipliers. [`optimise_multipliers`] minimises
//! γ* over (log τ, log θ): a scan of τ at θ = 1, then a compass search over every coordinate.

use crate::numeric::math;
use crate::numeric::search::{Stop, bisect};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::minimax_lqg::{DesignModel, ModelError, Part, Problem, Weights};

/// How α of a channel is read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reading {
    /// From the entrywise bound W (the paper's).
    Matrix,
    /// The least α with the channel's inequality pointwise over Ω.
    Gain,
}

/// Which rows of ξ share an IQC.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Grouping {
    /// One IQC for all of ξ (the paper's).
    One,
    /// One IQC per row of B2 that is not zero.
    Rows,
    /// Named groups of states (the rows of B2 they label); every row with a non-zero B2 entry in
    /// exactly one group.
    Groups(Vec<Vec<String>>),
}

/// The weights D_s of a channel on the nonlinear states.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// D_s = 1.
    Uniform,
    /// D_s,j ∝ Σ_{p∈s} (Σ_k W_pk)·W_pj.
    Weighted,
}

/// An uncertainty description: a name and its three choices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DescriptionSpec {
    /// Name in reports and settings.
    pub name: String,
    /// How α is read.
    pub reading: Reading,
    /// Which rows share an IQC.
    pub grouping: Grouping,
    /// The channels' weights.
    pub shape: Shape,
}

impl DescriptionSpec {
    fn new(name: &str, reading: Reading, grouping: Grouping, shape: Shape) -> Self {
        Self {
            name: name.to_string(),
            reading,
            grouping,
            shape,
        }
    }

    /// The descriptions computed by default, the paper's first.
    pub fn defaults() -> Vec<Self> {
        use Grouping::{One, Rows};
        use Reading::{Gain, Matrix};
        use Shape::{Uniform, Weighted};
        vec![
            Self::new("paper", Matrix, One, Uniform),
            Self::new("gain", Gain, One, Uniform),
            Self::new("rows", Matrix, Rows, Uniform),
            Self::new("rows-weighted", Matrix, Rows, Weighted),
            Self::new("gain-rows", Gain, Rows, Uniform),
            Self::new("gain-rows-weighted", Gain, Rows, Weighted),
        ]
    }
}

/// One IQC: `‖ξ_rows‖² ≤ α·Σ_j shape_j·Δx_{nonlinear j}²`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Channel {
    /// Name (the states of its rows).
    pub name: String,
    /// Rows of ξ (= rows of B2).
    pub rows: Vec<usize>,
    /// Weights on the nonlinear states (largest 1).
    pub shape: Vec<f64>,
    /// α used in the design (the certified upper bound when certified, else the lower estimate).
    pub alpha: f64,
    /// α from values attained at points of Ω.
    pub alpha_lower: f64,
    /// α that provably holds over Ω (`None` if not certified).
    pub alpha_upper: Option<f64>,
}

/// The rows of each channel of a grouping, with names. Rows where B2 is 0 (the measurement
/// noise of D2) join the channel of `measured` (the measured state's row), or the first one.
pub fn channel_rows(
    grouping: &Grouping,
    states: &[String],
    b2_diag: &[f64],
    measured: usize,
) -> Result<Vec<(String, Vec<usize>)>, String> {
    let n = states.len();
    let active: Vec<usize> = (0..n).filter(|&p| b2_diag[p] != 0.0).collect();
    let mut groups: Vec<(String, Vec<usize>)> = match grouping {
        Grouping::One => return Ok(vec![("all".to_string(), (0..n).collect())]),
        Grouping::Rows => active
            .iter()
            .map(|&p| (states[p].clone(), vec![p]))
            .collect(),
        Grouping::Groups(names) => {
            let mut out = Vec::new();
            let mut seen = vec![false; n];
            for g in names {
                let mut rows = Vec::new();
                for name in g {
                    let p = states.iter().position(|s| s == name).ok_or_else(|| {
                        format!(
                            "grouping: unknown state '{name}' (states: {})",
                            states.join(", ")
                        )
                    })?;
                    if seen[p] {
                        return Err(format!("grouping: state '{name}' is in two groups"));
                    }
                    seen[p] = true;
                    rows.push(p);
                }
                if rows.is_empty() {
                    return Err("grouping: an empty group".into());
                }
                out.push((g.join("+"), rows));
            }
            if let Some(&p) = active.iter().find(|&&p| !seen[p]) {
                return Err(format!(
                    "grouping: state '{}' (a non-zero row of B2) is in no group",
                    states[p]
                ));
            }
            out
        }
    };
    if groups.is_empty() {
        return Err("grouping: B2 has no non-zero row".into());
    }
    let listed: Vec<usize> = groups.iter().flat_map(|(_, r)| r.clone()).collect();
    let home = groups
        .iter()
        .position(|(_, r)| r.contains(&measured))
        .unwrap_or(0);
    for p in (0..n).filter(|p| !listed.contains(p)) {
        groups[home].1.push(p);
    }
    for g in &mut groups {
        g.1.sort_unstable();
    }
    Ok(groups)
}

/// Least weight of a weighted shape, relative to its largest: a state with no entry in W keeps a
/// weight, since a zero weight lets the rounding in the enclosures make a certified gain infinite.
pub const SHAPE_FLOOR: f64 = 1e-3;

/// The weighted shape of a set of rows from W (n × q): D_j = Σ_{p∈rows} (Σ_k W_pk)·W_pj, normalised
/// to largest 1 and floored at [`SHAPE_FLOOR`], and the largest D (the α of the matrix reading
/// with this shape).
pub fn weighted_shape(w: &DMatrix<f64>, rows: &[usize]) -> (Vec<f64>, f64) {
    let q = w.ncols();
    let d: Vec<f64> = (0..q)
        .map(|j| {
            rows.iter()
                .map(|&p| w.row(p).sum() * w[(p, j)])
                .sum::<f64>()
        })
        .collect();
    let max = d.iter().copied().fold(0.0, f64::max);
    if max > 0.0 {
        (d.iter().map(|v| (v / max).max(SHAPE_FLOOR)).collect(), max)
    } else {
        (vec![1.0; q], 0.0)
    }
}

/// The design model with its channels, before the multipliers.
#[derive(Debug, Clone)]
pub struct Described {
    /// A, B1, B2 (n × n), C2, D2 of the paper's model; its `c1` is not used.
    pub base: DesignModel,
    /// C̃1 (q × n), the selection of the nonlinear states.
    pub c1_tilde: DMatrix<f64>,
    /// The IQCs.
    pub channels: Vec<Channel>,
    /// The channel whose multiplier is τ itself (θ = 1): the one holding the rows of D2.
    pub reference: usize,
}

impl Described {
    /// From the base model and channels; the reference is the channel with the first row where
    /// D2 is not zero (channel 0 if none).
    pub fn new(base: DesignModel, c1_tilde: DMatrix<f64>, channels: Vec<Channel>) -> Self {
        let noise = (0..base.d2.ncols()).find(|&c| base.d2.column(c).iter().any(|v| *v != 0.0));
        let reference = noise
            .and_then(|r| channels.iter().position(|ch| ch.rows.contains(&r)))
            .unwrap_or(0);
        Self {
            base,
            c1_tilde,
            channels,
            reference,
        }
    }

    /// Number of channels.
    pub fn k(&self) -> usize {
        self.channels.len()
    }

    /// The design model with relative multipliers θ (one per channel; θ_ref is taken as 1):
    /// B2·Θ^{−1/2}, D2·Θ^{−1/2}, C1 = stacked √(θ_s·α_s)·diag(√D_s)·C̃1.
    pub fn scaled(&self, theta: &[f64]) -> DesignModel {
        let n = self.base.a.nrows();
        let q = self.c1_tilde.nrows();
        let th = |s: usize| if s == self.reference { 1.0 } else { theta[s] };
        let mut col_scale = vec![1.0; self.base.b2.ncols()];
        for (s, ch) in self.channels.iter().enumerate() {
            for &p in &ch.rows {
                col_scale[p] = 1.0 / th(s).sqrt();
            }
        }
        let mut b2 = self.base.b2.clone();
        let mut d2 = self.base.d2.clone();
        for (c, f) in col_scale.iter().enumerate() {
            b2.column_mut(c).scale_mut(*f);
            d2.column_mut(c).scale_mut(*f);
        }
        let mut c1 = DMatrix::zeros(q * self.k(), n);
        for (s, ch) in self.channels.iter().enumerate() {
            let g = (th(s) * ch.alpha).sqrt();
            for (r, w) in ch.shape.iter().enumerate() {
                let row = self.c1_tilde.row(r) * (g * w.sqrt());
                c1.row_mut(s * q + r).copy_from(&row);
            }
        }
        DesignModel {
            a: self.base.a.clone(),
            b1: self.base.b1.clone(),
            b2,
            c1,
            c2: self.base.c2.clone(),
            d2,
        }
    }
}

/// Options of the multiplier search.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MultiplierOptions {
    /// Range of the τ scan at θ = 1.
    pub tau_range: [f64; 2],
    /// Points of that scan (log-spaced).
    pub scan_points: usize,
    /// Range of the H∞ level γ searched (γ* outside it is reported as its end).
    pub gamma_range: [f64; 2],
    /// Relative tolerance of γ*.
    pub gamma_rel_tol: f64,
    /// First step of the compass search (decades).
    pub start_step: f64,
    /// First step when warm-started from a neighbouring problem (decades).
    pub warm_step: f64,
    /// Last step (decades).
    pub min_step: f64,
    /// Evaluations of γ* at most.
    pub max_evaluations: usize,
}

impl Default for MultiplierOptions {
    fn default() -> Self {
        Self {
            tau_range: [1e-6, 1e14],
            scan_points: 41,
            gamma_range: [1e-3, 1e3],
            gamma_rel_tol: 1e-3,
            start_step: 2.0,
            warm_step: 0.25,
            min_step: 0.01,
            max_evaluations: 800,
        }
    }
}

/// The best multipliers found, with the level they reach.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Multipliers {
    /// τ (the reference channel's multiplier).
    pub tau: f64,
    /// θ_s = τ_s/τ per channel (1 for the reference).
    pub theta: Vec<f64>,
    /// γ* there: a controller exists iff < 1 (infinite if above the search range).
    pub gamma: f64,
    /// The level (27) alone reaches there (the state-feedback half).
    pub gamma_x: f64,
    /// The level (26) alone reaches there (the filter half).
    pub gamma_y: f64,
    /// Evaluations of γ* spent.
    pub evaluations: usize,
}

/// Which conditions a level search tests.
#[derive(Debug, Clone, Copy)]
enum Which {
    All,
    Only(Part),
}

/// γ* of a prepared problem at τ: log bisection of the least level at which the conditions hold.
fn least_level(p: &Problem, tau: f64, which: Which, o: &MultiplierOptions) -> f64 {
    let holds = |g: f64| match which {
        Which::All => p.holds_at_level(tau, g).is_ok(),
        Which::Only(part) => p.part_holds_at_level(part, tau, g),
    };
    let (lo, hi) = (math::ln(o.gamma_range[0]), math::ln(o.gamma_range[1]));
    if !holds(math::exp(hi)) {
        return f64::INFINITY;
    }
    if holds(math::exp(lo)) {
        return math::exp(lo);
    }
    let stop = Stop::Width(math::ln_1p(o.gamma_rel_tol));
    math::exp(bisect(lo, hi, stop, |mid| holds(math::exp(mid))).1)
}

/// γ* at (log10 τ, log10 θ of the non-reference channels).
fn level_at(
    d: &Described,
    w: &Weights,
    u: &[f64],
    which: Which,
    o: &MultiplierOptions,
) -> Result<f64, ModelError> {
    let theta = theta_of(d, u);
    let p = Problem::new(&d.scaled(&theta), w)?;
    Ok(least_level(&p, math::powf(10f64, u[0]), which, o))
}

/// θ (one per channel) from the search coordinates.
fn theta_of(d: &Described, u: &[f64]) -> Vec<f64> {
    let mut it = u[1..].iter();
    (0..d.k())
        .map(|s| {
            if s == d.reference {
                1.0
            } else {
                math::powf(10f64, *it.next().expect("one coordinate per channel"))
            }
        })
        .collect()
}

/// Minimise γ* over the multipliers: a τ scan at θ = 1, then a compass search in log10 of every
/// multiplier. With `warm` (the multipliers of a neighbouring problem, e.g. the same description
/// at a nearby scale), the scan is skipped and the search starts there with the step `warm_step`
/// (falling back to the cold start if γ* is not finite there). A model that fails validation
/// (shapes, stabilisability, D2·D2ᵀ > 0) is an error.
pub fn optimise_multipliers(
    d: &Described,
    w: &Weights,
    o: &MultiplierOptions,
    warm: Option<&Multipliers>,
) -> Result<Multipliers, ModelError> {
    let dims = d.k();
    let mut evaluations = 0usize;
    let eval = |u: &[f64], evaluations: &mut usize| -> Result<f64, ModelError> {
        *evaluations += 1;
        level_at(d, w, u, Which::All, o)
    };
    let mut best_u = vec![0.0; dims];
    let mut best = f64::INFINITY;
    let mut step = o.start_step;
    if let Some(m) = warm.filter(|m| m.theta.len() == dims && m.tau > 0.0) {
        let mut u = vec![math::log10(m.tau)];
        u.extend(
            (0..dims)
                .filter(|&s| s != d.reference)
                .map(|s| math::log10(m.theta[s])),
        );
        best = eval(&u, &mut evaluations)?;
        best_u = u;
        step = o.warm_step;
    }
    if !best.is_finite() {
        // Scan τ at θ = 1.
        step = o.start_step;
        let (l0, l1) = (math::log10(o.tau_range[0]), math::log10(o.tau_range[1]));
        let pts = o.scan_points.max(2);
        for i in 0..pts {
            let mut u = vec![0.0; dims];
            u[0] = l0 + (l1 - l0) * i as f64 / (pts - 1) as f64;
            let g = eval(&u, &mut evaluations)?;
            if g < best {
                (best, best_u) = (g, u);
            }
        }
    }
    // Compass search (first improvement, step halved when no coordinate improves).
    while step >= o.min_step && evaluations < o.max_evaluations && best.is_finite() {
        let mut improved = false;
        for c in 0..dims {
            for sign in [1.0, -1.0] {
                let mut u = best_u.clone();
                u[c] += sign * step;
                let g = eval(&u, &mut evaluations)?;
                if g < best {
                    (best, best_u, improved) = (g, u, true);
                    break;
                }
            }
        }
        if !improved {
            step *= 0.5;
        }
    }
    let gamma_x = level_at(d, w, &best_u, Which::Only(Part::X), o)?;
    let gamma_y = level_at(d, w, &best_u, Which::Only(Part::Y), o)?;
    Ok(Multipliers {
        tau: math::powf(10f64, best_u[0]),
        theta: theta_of(d, &best_u),
        gamma: best,
        gamma_x,
        gamma_y,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn states() -> Vec<String> {
        ["delta", "omega", "Eqp", "Vtr"].map(String::from).to_vec()
    }

    #[test]
    fn groupings_give_their_channels_and_the_noise_row_joins_the_measured_state() {
        let b2 = [0.0, 0.5, 0.2, 50.0];
        let one = channel_rows(&Grouping::One, &states(), &b2, 3).unwrap();
        assert_eq!(one, vec![("all".to_string(), vec![0, 1, 2, 3])]);
        let rows = channel_rows(&Grouping::Rows, &states(), &b2, 3).unwrap();
        let names: Vec<&str> = rows.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["omega", "Eqp", "Vtr"]);
        assert_eq!(rows[2].1, vec![0, 3]);
        let g = Grouping::Groups(vec![vec!["omega".into(), "Eqp".into()], vec!["Vtr".into()]]);
        let groups = channel_rows(&g, &states(), &b2, 3).unwrap();
        assert_eq!(groups[0].1, vec![1, 2]);
        assert_eq!(groups[1].1, vec![0, 3]);
        let missing = Grouping::Groups(vec![vec!["omega".into()]]);
        let e = channel_rows(&missing, &states(), &b2, 3).unwrap_err();
        assert!(e.contains("'Eqp'"), "{e}");
        let twice = Grouping::Groups(vec![vec!["omega".into()], vec!["omega".into()]]);
        assert!(
            channel_rows(&twice, &states(), &b2, 3)
                .unwrap_err()
                .contains("two groups")
        );
        let unknown = Grouping::Groups(vec![vec!["speed".into()]]);
        assert!(
            channel_rows(&unknown, &states(), &b2, 3)
                .unwrap_err()
                .contains("'speed'")
        );
    }

    /// dx/dt = a·x + b1·ξ1 + b2·ξ2 (a < 0, no control authority), y = x + d·ξ0, with the IQCs
    /// |ξ1| ≤ |c1·x|, |ξ2| ≤ |c2·x|. With R → 0 and d → 0 the conditions reduce to the small-gain
    /// test of (27): γ ≥ (Σ b_s²/θ_s)^{1/2}·(Σ θ_s·c_s²)^{1/2}/|a|, least by Cauchy–Schwarz at
    /// θ_s ∝ |b_s/c_s|, where γ* = Σ|b_s·c_s|/|a|; one shared IQC gives ‖b‖·‖c‖/|a| instead.
    fn small_gain_case(structured: bool) -> (Described, Weights) {
        let (a, b, c) = (-1.0, [2.0, 0.5], [1.0, 3.0]);
        let base = DesignModel {
            a: DMatrix::from_element(1, 1, a),
            b1: DMatrix::from_element(1, 1, 0.0),
            b2: DMatrix::from_row_slice(1, 3, &[0.0, b[0], b[1]]),
            c1: DMatrix::zeros(1, 1),
            c2: DMatrix::from_element(1, 1, 1.0),
            d2: DMatrix::from_row_slice(1, 3, &[1e-4, 0.0, 0.0]),
        };
        let ch = |name: &str, rows: Vec<usize>, alpha: f64| Channel {
            name: name.into(),
            rows,
            shape: vec![1.0],
            alpha,
            alpha_lower: alpha,
            alpha_upper: None,
        };
        let channels = if structured {
            vec![
                ch("1", vec![0, 1], c[0] * c[0]),
                ch("2", vec![2], c[1] * c[1]),
            ]
        } else {
            vec![ch("all", vec![0, 1, 2], c[0] * c[0] + c[1] * c[1])]
        };
        let w = Weights {
            r: DMatrix::from_element(1, 1, 1e-10),
            g: DMatrix::from_element(1, 1, 1.0),
        };
        (
            Described::new(base, DMatrix::from_element(1, 1, 1.0), channels),
            w,
        )
    }

    #[test]
    fn the_multipliers_of_the_small_gain_case_are_found() {
        let (d, w) = small_gain_case(true);
        assert_eq!(d.reference, 0);
        let m = optimise_multipliers(&d, &w, &MultiplierOptions::default(), None).unwrap();
        // γ* = (2·1 + 0.5·3)/1 = 3.5 at θ2 = (0.5/3)/(2/1) = 1/12.
        assert!((m.gamma - 3.5).abs() / 3.5 < 0.01, "{m:?}");
        assert!((m.theta[1] * 12.0 - 1.0).abs() < 0.1, "{m:?}");
        assert_eq!(m.theta[0], 1.0);
        // The state-feedback half is what binds; the filter half (perfect measurement) does not.
        assert!(
            (m.gamma_x - m.gamma).abs() / m.gamma < 0.01 && m.gamma_y < m.gamma,
            "{m:?}"
        );
        // One shared IQC: ‖b‖·‖c‖ = √4.25·√10 ≈ 6.52.
        let (one, w) = small_gain_case(false);
        let u = optimise_multipliers(&one, &w, &MultiplierOptions::default(), None).unwrap();
        let expect = (4.25f64 * 10.0).sqrt();
        assert!((u.gamma - expect).abs() / expect < 0.01, "{u:?}");
    }

    #[test]
    fn the_weighted_shape_is_cauchy_schwarz_on_the_rows() {
        let w = DMatrix::from_row_slice(2, 2, &[3.0, 1.0, 0.0, 2.0]);
        let (shape, max) = weighted_shape(&w, &[0, 1]);
        // D = (4·3 + 2·0, 4·1 + 2·2) = (12, 8).
        assert_eq!(max, 12.0);
        assert!((shape[0] - 1.0).abs() < 1e-15 && (shape[1] - 8.0 / 12.0).abs() < 1e-15);
        // A state no row of the group depends on keeps the floor weight.
        let (shape, _) = weighted_shape(&w, &[1]);
        assert_eq!(shape, vec![SHAPE_FLOOR, 1.0]);
    }
}
