//! The largest region Ω on which a minimax LQG controller exists, per uncertainty description
//! ([`super::iqc`]), with the bounds certified ([`super::remainder`]).
//!
//! For a description and a scale s of Ω (half-widths s·h), the channels' α come from the bounds
//! over Ω(s), the multipliers from [`optimise_multipliers`], and the least H∞ level γ*(s) says
//! whether a controller exists (γ* < 1). γ* grows about linearly with s (the remainder is
//! quadratic, its gain over Ω linear in the size of Ω), so the search is a secant in log–log on
//! γ*(s) = 1 between a feasible and an infeasible scale, first with the α sampled at points of Ω
//! (cheap, a lower estimate), then with the certified upper bounds (dear): the certified search
//! starts just below the sampled edge and moves down until a certified scale is feasible.

use crate::numeric::math;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::iqc::{
    Channel, Described, DescriptionSpec, Grouping, MultiplierOptions, Multipliers, Reading, Shape,
    channel_rows, optimise_multipliers, weighted_shape,
};
use super::minimax_lqg::{DesignModel, ModelError, Weights};
use super::remainder::{
    CertifyOptions, MatrixReading, Region, RemainderModel, certify_gain, certify_matrix,
    sample_gain,
};
use super::uncertainty::{BoundOptions, cauchy_remainder_bound};

/// Settings of the uncertainty descriptions and of the search of the largest Ω.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UncertaintySettings {
    /// The descriptions computed and compared (the first, `paper`, is the one compared with the
    /// paper's α = 0.925).
    pub descriptions: Vec<DescriptionSpec>,
    /// The description the controller is designed with: `best` (the largest certified feasible
    /// scale; the earlier one in the list on a tie) or a name of `descriptions`.
    pub design_with: String,
    /// Design with the certified upper bounds (true) or with the sampled lower estimates (false:
    /// not rigorous, the pre-certification behaviour).
    pub certify: bool,
    /// The branch and bound of the certified bounds.
    pub certify_options: CertifyOptions,
    /// The multiplier search.
    pub multipliers: MultiplierOptions,
    /// Relative width of the scale bracket at which the sampled search stops.
    pub scale_tolerance: f64,
    /// Certified evaluations at most per description (each moves the scale down by the gap).
    pub certified_steps: usize,
}

impl Default for UncertaintySettings {
    fn default() -> Self {
        Self {
            descriptions: DescriptionSpec::defaults(),
            design_with: "best".into(),
            certify: true,
            certify_options: CertifyOptions::default(),
            multipliers: MultiplierOptions::default(),
            scale_tolerance: 0.01,
            certified_steps: 4,
        }
    }
}

/// What the search needs of the design model at every scale.
pub struct Setting<'a> {
    /// The model of the remainder.
    pub model: &'a dyn RemainderModel,
    /// State names (for channel names and groupings).
    pub states: Vec<String>,
    /// Operating point.
    pub x0: Vec<f64>,
    /// Half-widths of Ω at scale 1.
    pub half: Vec<f64>,
    /// A, B1, B2, C2, D2 (C1 unused).
    pub base: DesignModel,
    /// The weights.
    pub weights: Weights,
    /// Row of the measured state (the measurement noise joins its channel).
    pub measured: usize,
    /// The sampled bound's options (which states are nonlinear, the sampled W).
    pub bound: BoundOptions,
}

/// One evaluation of a description at one scale.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// Scale of Ω.
    pub scale: f64,
    /// Whether the channels' α are certified upper bounds (else sampled lower estimates).
    pub certified: bool,
    /// The IQCs.
    pub channels: Vec<Channel>,
    /// The best multipliers and the level γ* (< 1: a controller exists).
    pub multipliers: Multipliers,
}

impl Evaluation {
    /// Whether a controller exists.
    pub fn feasible(&self) -> bool {
        self.multipliers.gamma < 1.0
    }
}

/// A description's result: its evaluation at the full Ω and at the largest feasible scale found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DescriptionResult {
    /// The description.
    pub spec: DescriptionSpec,
    /// At scale 1 (the paper's Ω), with the sampled α and, if certifying, the certified ones.
    pub at_full: Vec<Evaluation>,
    /// The largest scale found feasible with the α the design uses (certified if certifying).
    pub largest: Option<Evaluation>,
    /// The smallest scale found infeasible above it (what fails there: its γ_X and γ_Y).
    pub infeasible_above: Option<Evaluation>,
    /// Every evaluation, in order: (scale, certified, γ*).
    pub steps: Vec<(f64, bool, f64)>,
    /// Why no feasible scale was found, if none was.
    pub failure: Option<String>,
}

/// Gain readings done at one scale: (rows, shape bits) → (sampled lower, certified upper).
type GainCache = Vec<((Vec<usize>, Vec<u64>), (f64, Option<f64>))>;

/// The bounds over Ω(s) that the descriptions read their α from.
struct ScaleBounds {
    scale: f64,
    nonlinear: Vec<usize>,
    c1_tilde: DMatrix<f64>,
    /// W sampled (grid and compass search; values attained in Ω).
    w_sampled: DMatrix<f64>,
    /// W certified.
    w_certified: Option<MatrixReading>,
    /// Gain readings done: (rows, shape bits) → (sampled lower, certified upper).
    gains: GainCache,
}

/// The bounds at each scale evaluated, shared by the descriptions.
pub struct BoundCache<'a> {
    setting: &'a Setting<'a>,
    certify: CertifyOptions,
    scales: Vec<ScaleBounds>,
}

impl<'a> BoundCache<'a> {
    /// An empty cache.
    pub fn new(setting: &'a Setting<'a>, certify: CertifyOptions) -> Self {
        Self {
            setting,
            certify,
            scales: Vec::new(),
        }
    }

    fn half_at(&self, scale: f64) -> Vec<f64> {
        self.setting.half.iter().map(|h| h * scale).collect()
    }

    fn b2_pinv(&self) -> Vec<f64> {
        let b2 = &self.setting.base.b2;
        (0..b2.nrows())
            .map(|p| {
                let v = b2[(p, p.min(b2.ncols() - 1))];
                if v != 0.0 { 1.0 / v } else { 0.0 }
            })
            .collect()
    }

    fn at(&mut self, scale: f64) -> usize {
        if let Some(i) = self.scales.iter().position(|b| b.scale == scale) {
            return i;
        }
        let s = self.setting;
        let half = self.half_at(scale);
        let b2_pinv = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(self.b2_pinv()));
        let jac = |x: &[f64]| s.model.jacobian(x);
        let sampled = cauchy_remainder_bound(&jac, &s.x0, &half, &b2_pinv, &s.bound);
        self.scales.push(ScaleBounds {
            scale,
            nonlinear: sampled.nonlinear.clone(),
            c1_tilde: sampled.c1_tilde.clone(),
            w_sampled: sampled.w,
            w_certified: None,
            gains: Vec::new(),
        });
        self.scales.len() - 1
    }

    fn region<'b>(&'b self, i: usize, half: &'b [f64], b2_pinv: &'b [f64]) -> Region<'b> {
        Region {
            model: self.setting.model,
            x0: &self.setting.x0,
            half,
            nonlinear: &self.scales[i].nonlinear,
            a: &self.setting.base.a,
            b2_pinv,
        }
    }

    fn w_certified(&mut self, i: usize) -> DMatrix<f64> {
        if self.scales[i].w_certified.is_none() {
            let half = self.half_at(self.scales[i].scale);
            let b2p = self.b2_pinv();
            let r = {
                let region = self.region(i, &half, &b2p);
                certify_matrix(&region, Some(&self.scales[i].w_sampled), &self.certify)
            };
            self.scales[i].w_certified = Some(r);
        }
        self.scales[i]
            .w_certified
            .as_ref()
            .expect("just computed")
            .upper
            .clone()
    }

    fn gain(
        &mut self,
        i: usize,
        rows: &[usize],
        shape: &[f64],
        certified: bool,
    ) -> (f64, Option<f64>) {
        let key = (
            rows.to_vec(),
            shape.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        );
        let pos = self.scales[i].gains.iter().position(|(k, _)| *k == key);
        if let Some(p) = pos {
            let v = self.scales[i].gains[p].1;
            if !certified || v.1.is_some() {
                return v;
            }
        }
        let half = self.half_at(self.scales[i].scale);
        let b2p = self.b2_pinv();
        let v = {
            let region = self.region(i, &half, &b2p);
            if certified {
                let g = certify_gain(&region, rows, shape, &self.certify);
                (g.lower, Some(g.upper))
            } else {
                (sample_gain(&region, rows, shape, &self.certify).0, None)
            }
        };
        match pos {
            Some(p) => self.scales[i].gains[p].1 = v,
            None => self.scales[i].gains.push((key, v)),
        }
        v
    }

    /// Compute the gain readings of `wanted` (rows, shape) not yet in the cache, in parallel.
    fn gains_parallel(&mut self, i: usize, wanted: &[(Vec<usize>, Vec<f64>)], certified: bool) {
        let key = |rows: &[usize], shape: &[f64]| {
            (
                rows.to_vec(),
                shape.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            )
        };
        let missing: Vec<&(Vec<usize>, Vec<f64>)> = wanted
            .iter()
            .filter(|(rows, shape)| {
                let k = key(rows, shape);
                !self.scales[i]
                    .gains
                    .iter()
                    .any(|(kk, v)| *kk == k && (!certified || v.1.is_some()))
            })
            .collect();
        let half = self.half_at(self.scales[i].scale);
        let b2p = self.b2_pinv();
        let done: Vec<(f64, Option<f64>)> = {
            let region = self.region(i, &half, &b2p);
            let opts = &self.certify;
            crate::parallel::map(&missing, |(rows, shape)| {
                if certified {
                    let g = certify_gain(&region, rows, shape, opts);
                    (g.lower, Some(g.upper))
                } else {
                    (sample_gain(&region, rows, shape, opts).0, None)
                }
            })
        };
        for ((rows, shape), v) in missing.into_iter().zip(done) {
            let k = key(rows, shape);
            match self.scales[i].gains.iter().position(|(kk, _)| *kk == k) {
                Some(p) => self.scales[i].gains[p].1 = v,
                None => self.scales[i].gains.push((k, v)),
            }
        }
    }

    /// The description at a scale: its channels (α sampled, or certified upper bounds).
    pub fn describe(
        &mut self,
        spec: &DescriptionSpec,
        scale: f64,
        certified: bool,
    ) -> Result<Described, String> {
        let i = self.at(scale);
        let s = self.setting;
        let b2_diag: Vec<f64> = (0..s.base.b2.nrows()).map(|p| s.base.b2[(p, p)]).collect();
        let groups = channel_rows(&spec.grouping, &s.states, &b2_diag, s.measured)?;
        let w_lo = self.scales[i].w_sampled.clone();
        // The matrix reading needs W certified; the gain reading only takes its weights from W,
        // and any fixed weights are valid there (its α is certified for them): the sampled W.
        let w_up = if certified && spec.reading == Reading::Matrix {
            Some(self.w_certified(i))
        } else {
            None
        };
        let q = self.scales[i].nonlinear.len();
        // The gain readings this description needs, computed on parallel threads first.
        if spec.reading == Reading::Gain {
            let w_shape = w_up.as_ref().unwrap_or(&w_lo);
            let wanted: Vec<(Vec<usize>, Vec<f64>)> = groups
                .iter()
                .map(|(_, rows)| {
                    let shape = match spec.shape {
                        Shape::Uniform => vec![1.0; q],
                        Shape::Weighted => weighted_shape(w_shape, rows).0,
                    };
                    (rows.clone(), shape)
                })
                .collect();
            self.gains_parallel(i, &wanted, certified);
        }
        let mut channels = Vec::new();
        for (name, rows) in groups {
            let w_shape = w_up.as_ref().unwrap_or(&w_lo);
            let shape = match spec.shape {
                Shape::Uniform => vec![1.0; q],
                Shape::Weighted => weighted_shape(w_shape, &rows).0,
            };
            let (lower, upper) = match spec.reading {
                Reading::Matrix => {
                    let read = |w: &DMatrix<f64>| match spec.shape {
                        Shape::Uniform => {
                            let sub = DMatrix::from_fn(rows.len(), q, |r, c| w[(rows[r], c)]);
                            super::uncertainty::spectral_norm(&sub).powi(2)
                        }
                        Shape::Weighted => {
                            // ‖ξ_s‖² ≤ Σ_j D_j·z_j² with D from this W, against the fixed shape.
                            let (d, max) = weighted_shape(w, &rows);
                            let (d_shape, _) = weighted_shape(w_shape, &rows);
                            d.iter()
                                .zip(&d_shape)
                                .filter(|(_, ds)| **ds > 0.0)
                                .map(|(dv, ds)| dv * max / ds)
                                .fold(0.0, f64::max)
                        }
                    };
                    (read(&w_lo), w_up.as_ref().map(read))
                }
                Reading::Gain => self.gain(i, &rows, &shape, certified),
            };
            channels.push(Channel {
                name,
                alpha: upper.unwrap_or(lower),
                alpha_lower: lower,
                alpha_upper: upper,
                rows,
                shape,
            });
        }
        let c1_tilde = self.scales[i].c1_tilde.clone();
        Ok(Described::new(s.base.clone(), c1_tilde, channels))
    }

    /// The nonlinear states at a scale (the rows of C̃1).
    pub fn nonlinear(&mut self, scale: f64) -> Vec<usize> {
        let i = self.at(scale);
        self.scales[i].nonlinear.clone()
    }

    /// The certified matrix reading at a scale, if it was computed.
    pub fn matrix_reading(&self, scale: f64) -> Option<&MatrixReading> {
        self.scales
            .iter()
            .find(|b| b.scale == scale)
            .and_then(|b| b.w_certified.as_ref())
    }
}

/// Evaluate a description at a scale.
pub fn evaluate(
    cache: &mut BoundCache,
    spec: &DescriptionSpec,
    scale: f64,
    certified: bool,
    opts: &MultiplierOptions,
    warm: Option<&Multipliers>,
) -> Result<Evaluation, String> {
    let t0 = std::time::Instant::now();
    let d = cache.describe(spec, scale, certified)?;
    let t1 = t0.elapsed();
    let multipliers = optimise_multipliers(&d, &cache.setting.weights, opts, warm)
        .map_err(|e: ModelError| e.to_string())?;
    if std::env::var("GRIDFMU_DEBUG").is_ok() {
        eprintln!(
            "evaluate {} at {scale:.6} certified {certified}: bounds {t1:?}, multipliers {:?} ({} evals), gamma {:.4}",
            spec.name,
            t0.elapsed() - t1,
            multipliers.evaluations,
            multipliers.gamma
        );
    }
    Ok(Evaluation {
        scale,
        certified,
        channels: d.channels,
        multipliers,
    })
}

/// The next scale to try: the log–log secant through the two latest evaluations towards
/// γ* = `target`, kept strictly inside the bracket (else its geometric midpoint).
fn next_scale(points: &[(f64, f64)], lo: Option<f64>, hi: f64, target: f64) -> f64 {
    let inside = |s: f64| s > lo.unwrap_or(0.0) && s < hi && s.is_finite();
    let n = points.len();
    let guess = if n >= 2 && points[n - 1].1.is_finite() && points[n - 2].1.is_finite() {
        let (s1, g1) = (math::ln(points[n - 2].0), math::ln(points[n - 2].1));
        let (s2, g2) = (math::ln(points[n - 1].0), math::ln(points[n - 1].1));
        if (g2 - g1).abs() > 1e-12 {
            math::exp(s2 + (math::ln(target) - g2) * (s2 - s1) / (g2 - g1))
        } else {
            f64::NAN
        }
    } else if n >= 1 && points[n - 1].1.is_finite() {
        // γ* ∝ s.
        points[n - 1].0 * target / points[n - 1].1
    } else {
        f64::NAN
    };
    match lo {
        // Kept at least a tenth of the bracket (in log scale) from either end, so that a secant
        // that keeps landing on one side still shrinks the bracket.
        Some(l) => {
            let (a, b) = (math::ln(l), math::ln(hi));
            let g = if inside(guess) {
                math::ln(guess)
            } else {
                0.5 * (a + b)
            };
            math::exp(g.clamp(a + 0.1 * (b - a), b - 0.1 * (b - a)))
        }
        None if inside(guess) => guess,
        // No feasible scale yet and no usable secant (γ* is quantised by its bisection, so two
        // close scales can give the same value): γ* ∝ s from the latest finite point, at least 1 %
        // below it; a tenth of the bracket if there is none.
        None => points
            .iter()
            .rev()
            .find(|p| p.1.is_finite() && p.1 > 0.0)
            .map_or(hi * 0.1, |&(s, g)| (s * target / g).min(s * 0.99)),
    }
}

/// The largest scale in [`smallest`, `largest`] at which a description gives a controller,
/// sampled then certified.
///
/// Sampled phase: from scale 1, secant steps on log γ*(s) towards γ* = 0.995 until a feasible
/// and an infeasible scale are within `scale_tolerance`. Certified phase: the α that provably hold
/// are at least the sampled ones, so the certified edge lies at or below the sampled one; start
/// below it by half the branch and bound's tolerance and step down (secant through the certified
/// evaluations, at most `certified_steps` times) until a certified scale is feasible: that is
/// the result, the true certified edge lying between it and the last infeasible scale. At scale 1 the certified α are computed for the single-IQC descriptions
/// only (the paper's α* and its gap); the others are infeasible there already with the sampled
/// ones, which are lower bounds.
pub fn largest_scale(
    cache: &mut BoundCache,
    spec: &DescriptionSpec,
    settings: &UncertaintySettings,
    smallest: f64,
    largest: f64,
) -> DescriptionResult {
    let opts = &settings.multipliers;
    let mut result = DescriptionResult {
        spec: spec.clone(),
        at_full: Vec::new(),
        largest: None,
        infeasible_above: None,
        steps: Vec::new(),
        failure: None,
    };
    let mut warm: Option<Multipliers> = None;
    let mut run = |scale: f64, certified: bool, result: &mut DescriptionResult| {
        let e = evaluate(cache, spec, scale, certified, opts, warm.as_ref());
        if let Ok(e) = &e {
            result.steps.push((scale, certified, e.multipliers.gamma));
            if e.multipliers.gamma.is_finite() {
                warm = Some(e.multipliers.clone());
            }
        }
        e
    };
    let target = 0.995;
    let full = match run(largest, false, &mut result) {
        Ok(e) => e,
        Err(why) => {
            result.failure = Some(why);
            return result;
        }
    };
    if largest == 1.0 {
        result.at_full.push(full.clone());
    } else if let Ok(e) = run(1.0, false, &mut result) {
        result.at_full.push(e);
    }
    let mut points = vec![(largest, full.multipliers.gamma)];
    let (mut lo, mut hi): (Option<Evaluation>, Option<Evaluation>) = if full.feasible() {
        (Some(full), None)
    } else {
        (None, Some(full))
    };
    for _ in 0..30 {
        let Some(h) = &hi else { break };
        if lo
            .as_ref()
            .is_some_and(|l| h.scale / l.scale < 1.0 + settings.scale_tolerance)
        {
            break;
        }
        let s = next_scale(&points, lo.as_ref().map(|l| l.scale), h.scale, target);
        if s < smallest {
            break;
        }
        match run(s, false, &mut result) {
            Ok(e) => {
                points.push((s, e.multipliers.gamma));
                if e.feasible() {
                    lo = Some(e);
                } else {
                    hi = Some(e);
                }
            }
            Err(why) => {
                result.failure = Some(why);
                return result;
            }
        }
    }
    let Some(sampled_edge) = lo else {
        result.failure = Some(format!(
            "no feasible scale down to {smallest:.1e} even with the sampled α"
        ));
        result.infeasible_above = hi;
        return result;
    };
    if !settings.certify {
        result.largest = Some(sampled_edge);
        result.infeasible_above = hi;
        return result;
    }
    if is_single(spec) {
        match run(1.0, true, &mut result) {
            Ok(e) => result.at_full.push(e),
            Err(why) => result.failure = Some(why),
        }
    }
    // The certified α exceed the sampled ones by up to the branch and bound's tolerance, γ* grows
    // about as √α: start that much below the sampled edge.
    let gap = 0.5 * (settings.certify_options.rel_tol + settings.certify_options.abs_tol);
    let mut c_lo: Option<Evaluation> = None;
    let mut c_hi: Option<Evaluation> = None;
    let mut pts: Vec<(f64, f64)> = Vec::new();
    let mut s = sampled_edge.scale / (1.0 + gap);
    for _ in 0..settings.certified_steps.max(1) {
        if s < smallest {
            break;
        }
        match run(s, true, &mut result) {
            Ok(e) => {
                pts.push((s, e.multipliers.gamma));
                if e.feasible() {
                    c_lo = Some(e);
                    break;
                }
                c_hi = Some(e);
            }
            Err(why) => {
                result.failure = Some(why);
                break;
            }
        }
        let upper = c_hi.as_ref().map_or(largest, |h| h.scale);
        s = next_scale(&pts, None, upper, target);
    }
    if c_lo.is_none() && result.failure.is_none() {
        result.failure = Some(format!(
            "no certified feasible scale found in {} steps below the sampled edge {:.4}",
            settings.certified_steps, sampled_edge.scale
        ));
    }
    result.largest = c_lo;
    result.infeasible_above = c_hi.or(hi);
    result
}

/// The description chosen by `design_with` among the results (by name, or the best).
pub fn chosen<'r>(
    results: &'r [DescriptionResult],
    design_with: &str,
) -> Result<&'r DescriptionResult, String> {
    if design_with == "best" {
        results
            .iter()
            .filter(|r| r.largest.is_some())
            .fold(None::<&DescriptionResult>, |best, r| match best {
                Some(b)
                    if b.largest.as_ref().map(|e| e.scale)
                        >= r.largest.as_ref().map(|e| e.scale) =>
                {
                    Some(b)
                }
                _ => Some(r),
            })
            .ok_or_else(|| "no description gives a feasible controller at any scale tried".into())
    } else {
        let r = results
            .iter()
            .find(|r| r.spec.name == design_with)
            .ok_or_else(|| {
                format!(
                    "design_with = '{design_with}' names no description (have: {})",
                    results
                        .iter()
                        .map(|r| r.spec.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })?;
        if r.largest.is_none() {
            return Err(format!(
                "description '{design_with}' gives no feasible controller: {}",
                r.failure.as_deref().unwrap_or("infeasible")
            ));
        }
        Ok(r)
    }
}

/// Whether a grouping is the paper's (one IQC).
pub fn is_single(spec: &DescriptionSpec) -> bool {
    spec.grouping == Grouping::One
}

#[cfg(test)]
mod tests {
    use super::next_scale;
    use crate::numeric::math;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs()
    }

    /// On γ*(s) = c·s^k (a line in log–log) the secant through two points lands on the scale
    /// where γ* = target: s = (target/c)^(1/k).
    #[test]
    fn the_secant_solves_a_power_law_in_one_step() {
        let (c, k, target) = (2.0f64, 1.5f64, 0.995f64);
        let g = |s: f64| c * math::powf(s, k);
        let want = math::powf(target / c, 1.0 / k);
        let pts = [(1.0, g(1.0)), (0.8, g(0.8))];
        // No feasible scale yet: the secant itself, inside (0, hi).
        assert!(close(next_scale(&pts, None, 0.8, target), want), "{want}");
        // Bracketed and far from both ends: the secant too.
        assert!(close(next_scale(&pts, Some(0.3), 0.8, target), want));
        // One point: γ* ∝ s.
        assert!(close(next_scale(&pts[..1], None, 1.0, target), target / c));
    }

    #[test]
    fn a_bracketed_step_stays_a_tenth_of_the_bracket_inside_it() {
        let (lo, hi) = (0.1f64, 1.0f64);
        let (a, b) = (math::ln(lo), math::ln(hi));
        let near_lo = math::exp(a + 0.1 * (b - a));
        let near_hi = math::exp(b - 0.1 * (b - a));
        // A secant landing just above lo (γ* = 10·s): kept a tenth of the bracket away.
        let pts = [(0.2, 2.0), (0.15, 1.5)];
        let s = next_scale(&pts, Some(lo), hi, 1.01);
        assert!(close(s, near_lo), "{s} vs {near_lo}");
        // Landing just below hi (γ* = s/0.99): likewise.
        let pts = [(2.0, 2.0 / 0.99), (1.5, 1.5 / 0.99)];
        assert!(close(next_scale(&pts, Some(lo), hi, 0.999), near_hi));
        // No usable secant (flat γ*): the geometric midpoint.
        let pts = [(0.5, 1.2), (0.4, 1.2)];
        assert!(close(
            next_scale(&pts, Some(lo), hi, 0.995),
            (lo * hi).sqrt()
        ));
    }

    #[test]
    fn without_a_feasible_scale_it_steps_down_at_least_one_percent() {
        // Flat γ* above the target: γ* ∝ s from the latest point, 0.5·0.995/1.2, is below 0.99·0.5.
        let pts = [(0.6, 1.2), (0.5, 1.2)];
        assert!(close(next_scale(&pts, None, 0.5, 0.995), 0.5 * 0.995 / 1.2));
        // A γ* barely above target would give a step under 1 %: at least 1 %.
        let pts = [(0.6, 1.0), (0.5, 1.0)];
        assert!(close(next_scale(&pts, None, 0.5, 0.995), 0.5 * 0.99));
        // No finite γ* at all: a tenth of hi.
        let pts = [(0.6, f64::INFINITY)];
        assert!(close(next_scale(&pts, None, 0.6, 0.995), 0.06));
    }
}
