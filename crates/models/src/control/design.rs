//! The design pipeline of the paper (§4–6), from the plant to a design file:
//!
//! 1. the local design model of the controlled unit (G4 with exciter, transducer and IM4 against
//!    the Thevenin equivalent of the rest, [`LocalModel`]): A = ∂f/∂x and B1 = ∂f/∂u at the
//!    operating point (analytic), B2 = diag(0, 1/(2H), (Xd − X'd)/T'd0, 1/Tr, (X − X')/T'dom,
//!    1/(2Hm), (X − X')/T'dom) (paper eq 15), C2 = e_Vtrᵀ, D2 = d·e1ᵀ (docs/model.md §D6);
//! 2. the uncertainty descriptions ([`iqc`]): the paper's single IQC with α = ‖W‖₂², and the
//!    gain reading, one IQC per row of B2 and weighted shapes beside it, each with its bounds
//!    certified by branch and bound ([`super::remainder`]) and its multipliers searched;
//! 3. the polytope iteration of paper §5 steps 2–4 per description ([`feasibility`]): the largest
//!    scale of Ω at which a controller exists, sampled then certified;
//! 4. the description with the largest certified scale; the controller at the largest fraction of
//!    that edge where it is stable (an unstable controller with output limits winds up);
//! 5. minimax LQG with the τ line search on the scaled model ([`minimax_lqg::optimise`]);
//! 6. the PSS of G2: tuned by phase compensation ([`pss_tuning`]) with the voltage controller in
//!    the loop (Design A) or with G4 at fixed field before it (Design B), or the paper's constants;
//! 7. the closed-loop modes of the full plant with both controllers inside it.
//!
//! Every setting is in [`DesignSettings`] (defaults documented there and in docs/design.md).

use crate::numeric::math;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use serde_json::json;

use super::design_file::{ControllerMatrices, DesignFile, EnhancedSection, VectorOrRows};
use super::enhanced::{self, EnhancedDesign, EnhancedSettings};
use super::feasibility::{
    self, BoundCache, DescriptionResult, Setting, UncertaintySettings, largest_scale,
};
use super::iqc::{self, Described, DescriptionSpec, Multipliers};
use super::minimax_lqg::{self, DesignModel, MinimaxDesign, MinimaxError, MinimaxOptions, Weights};
use super::minimax_lqg::{ConditionMap, condition_map};
use super::pss::LeadLagPss;
use super::pss_tuning::{self, ModeSummary, PssTuning, PssTuningOptions, TuningError};
use super::rows_of;
use super::uncertainty::{Bound, BoundOptions, cauchy_remainder_bound};
use crate::numeric::{Dual, Interval};
use crate::power::case::{Case, LinearVoltageController};
use crate::power::modal::{self, ModalError, Mode};
use crate::power::plant::local::{LocalModel, idx};
use crate::power::plant::{
    Configuration, Plant, PlantConfig, PlantError, StudyGenerators, Supplementary, config::Enhanced,
};

/// Half-widths of the polytope Ω around the operating point (docs/model.md §P4, the paper's own Ω).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Polytope {
    /// |δ − δ0| (degrees).
    pub delta_deg: f64,
    /// |ω − ω0| (pu).
    pub omega_pu: f64,
    /// |E'q − E'q0| (pu).
    pub eqp_pu: f64,
    /// |Vtr − Vtr0| (pu).
    pub vtr_pu: f64,
    /// |δm − δm0| (degrees).
    pub delta_m_deg: f64,
    /// |s − s0| (pu).
    pub slip_pu: f64,
    /// |E'm − E'm0| (pu).
    pub em_pu: f64,
}

impl Default for Polytope {
    fn default() -> Self {
        // docs/model.md §P4: the polytope of the paper's feasible design (α = 0.925).
        Self {
            delta_deg: 45.0,
            omega_pu: 0.375,
            eqp_pu: 0.435,
            vtr_pu: 0.275,
            delta_m_deg: 41.19,
            slip_pu: 0.225,
            em_pu: 0.25,
        }
    }
}

impl Polytope {
    /// Half-widths in state units (rad, pu), state order of the local model, times `scale`.
    pub fn half_widths(&self, n: usize, scale: f64) -> Vec<f64> {
        let all = [
            self.delta_deg.to_radians(),
            self.omega_pu,
            self.eqp_pu,
            self.vtr_pu,
            self.delta_m_deg.to_radians(),
            self.slip_pu,
            self.em_pu,
        ];
        all[..n].iter().map(|h| h * scale).collect()
    }
}

/// Where Ω comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PolytopeSource {
    /// The paper's corners ([`Polytope::default`], or the `[polytope]` settings).
    Paper,
    /// The largest excursions of simulated faults (paper §5 step 1), times a margin
    /// ([`FaultPolytope`]).
    Faults,
}

/// Ω from the excursions of simulated faults (paper §5 step 1): each scenario run on the plant
/// under `configuration`, the largest |x − x0| of the controlled unit's seven states over the runs
/// that ride through (angles measured from the centre of inertia; the motor's δm and E'm from its
/// dq emf), times `margin`. Runs that end early (loss of synchronism) are left out and reported.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FaultPolytope {
    /// Scenario names (docs/model.md §D5 and docs/model.md §Product).
    pub scenarios: Vec<String>,
    /// Configuration the faults are simulated in.
    pub configuration: Configuration,
    /// Simulated time per run (s).
    pub stop: f64,
    /// Factor on the largest excursion.
    pub margin: f64,
}

impl Default for FaultPolytope {
    fn default() -> Self {
        Self {
            scenarios: [
                "line16-19-3ph",
                "line5-6-2lg",
                "bus20-load-step",
                "bus20-3ph",
            ]
            .map(String::from)
            .to_vec(),
            configuration: Configuration::Avr,
            stop: 10.0,
            margin: 1.2,
        }
    }
}

/// One simulated fault of [`FaultPolytope`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaultRun {
    /// Scenario.
    pub scenario: String,
    /// Whether it rode through (else left out of Ω).
    pub rode_through: bool,
    /// Largest |x − x0| per state of the local model (rad, pu).
    pub excursion: Vec<f64>,
}

/// The polytope iteration (paper §5 steps 2–4): the largest scale of Ω at which a controller
/// exists is searched in [`shrink_to`, `enlarge_up_to`] (per uncertainty description,
/// [`feasibility::largest_scale`]).
///
/// [`shrink_to`]: PolytopeSearch::shrink_to
/// [`enlarge_up_to`]: PolytopeSearch::enlarge_up_to
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PolytopeSearch {
    /// Largest scale of Ω tried (1 = the paper's Ω at most).
    pub enlarge_up_to: f64,
    /// Smallest scale tried.
    pub shrink_to: f64,
    /// The controller is designed at this fraction of the largest feasible scale (1 = at the edge,
    /// the paper's step 4; below 1 the multipliers have room, γ* < 1, and the controller is
    /// further from the singular worst case).
    pub design_fraction: f64,
    /// Require a stable controller (Ac Hurwitz): from `design_fraction` the scale is lowered by
    /// `fraction_step` until the synthesised controller is stable. An unstable controller with
    /// output limits winds up (its states grow while the output sits on the limit).
    pub stable_controller: bool,
    /// Factor between the fractions tried.
    pub fraction_step: f64,
    /// Smallest fraction tried.
    pub min_fraction: f64,
}

impl Default for PolytopeSearch {
    fn default() -> Self {
        Self {
            enlarge_up_to: 1.0,
            shrink_to: 1e-4,
            design_fraction: 1.0,
            stable_controller: true,
            fraction_step: 0.8,
            min_fraction: 0.01,
        }
    }
}

/// Which feasible τ the controller is built at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TauChoice {
    /// The least cost bound V_τ (the paper's line search, eq 25).
    LeastCost,
    /// The τ of the multiplier search, where the H∞ level γ* is least: the farthest from the
    /// edge of feasibility.
    MostRobust,
}

/// Which PSS the design carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PssChoice {
    /// Tuned by phase compensation for the design order ([`pss_tuning`]).
    Tuned,
    /// The paper's constants (docs/model.md §P6).
    Paper,
}

/// Design order (paper §7): A = voltage controller first, then the PSS with it in the loop; B = the
/// PSS first (G4 at fixed field), then the voltage controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum DesignOrder {
    /// Design A.
    A,
    /// Design B.
    B,
}

impl std::str::FromStr for DesignOrder {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "A" | "a" => Ok(Self::A),
            "B" | "b" => Ok(Self::B),
            o => Err(format!("unknown design order '{o}' (A or B)")),
        }
    }
}

/// Every setting of the pipeline, with the project's defaults (docs/design.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DesignSettings {
    /// Generator carrying the voltage controller (paper: G4).
    pub vc_generator: u32,
    /// Generator carrying the PSS (paper: G2).
    pub pss_generator: u32,
    /// Where Ω comes from.
    pub polytope_source: PolytopeSource,
    /// Ω when `polytope_source = "paper"`.
    pub polytope: Polytope,
    /// How Ω is made when `polytope_source = "faults"`.
    pub fault_polytope: FaultPolytope,
    /// The sampled bound's search (grid and compass; which states are nonlinear).
    pub bound: BoundOptions,
    /// The polytope iteration.
    pub polytope_search: PolytopeSearch,
    /// The uncertainty descriptions, their certified bounds and multipliers, and which one the
    /// controller is designed with.
    pub uncertainty: UncertaintySettings,
    /// Diagonal of R (state weights; empty = identity). Units: 1/(state unit)².
    pub r_diag: Vec<f64>,
    /// G (input weight, 1/pu²).
    pub g: f64,
    /// d of D2 = d·e1ᵀ (pu): as small as the solvers allow (docs/model.md §D6).
    pub d2: f64,
    /// The τ search.
    pub tau: MinimaxOptions,
    /// Which feasible τ the controller is built at.
    pub tau_choice: TauChoice,
    /// Vc output limits (pu).
    pub vc_limits: [f64; 2],
    /// The PSS.
    pub pss: PssChoice,
    /// PSS tuning options.
    pub pss_tuning: PssTuningOptions,
    /// The enhanced controller (beyond the paper; docs/design.md, "The enhanced controller").
    pub enhanced: EnhancedSettings,
}

impl DesignSettings {
    /// The generators the design puts its controllers on.
    pub fn generators(&self) -> StudyGenerators {
        StudyGenerators {
            vc: self.vc_generator,
            pss: self.pss_generator,
        }
    }

    /// The plant configuration `configuration` with the controllers on [`Self::generators`].
    fn plant_config(&self, configuration: Configuration) -> PlantConfig {
        PlantConfig {
            generators: self.generators(),
            ..PlantConfig::new(configuration)
        }
    }
}

impl Default for DesignSettings {
    fn default() -> Self {
        let generators = StudyGenerators::default();
        Self {
            vc_generator: generators.vc,
            pss_generator: generators.pss,
            polytope_source: PolytopeSource::Paper,
            polytope: Polytope::default(),
            fault_polytope: FaultPolytope::default(),
            bound: BoundOptions::default(),
            polytope_search: PolytopeSearch::default(),
            uncertainty: UncertaintySettings::default(),
            r_diag: Vec::new(),
            g: 1.0,
            d2: 0.01,
            tau: MinimaxOptions::default(),
            tau_choice: TauChoice::LeastCost,
            vc_limits: [-0.1, 0.1],
            pss: PssChoice::Tuned,
            pss_tuning: PssTuningOptions::default(),
            enhanced: EnhancedSettings::default(),
        }
    }
}

/// Why the pipeline failed (an infeasible design is one of these, with its reason).
#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    /// The plant could not be built.
    #[error(transparent)]
    Plant(#[from] PlantError),
    /// Modal analysis failed.
    #[error(transparent)]
    Modal(#[from] ModalError),
    /// No minimax controller at any polytope scale tried.
    #[error("infeasible: no minimax LQG controller down to polytope scale {scale}: {source}")]
    Infeasible {
        /// Smallest scale tried.
        scale: f64,
        /// Why (at that scale).
        source: MinimaxError,
    },
    /// The PSS tuning failed.
    #[error(transparent)]
    Tuning(#[from] TuningError),
    /// Settings out of range.
    #[error("design settings: {0}")]
    Settings(String),
}

/// The voltage-controller half of the design (shared by both orders).
#[derive(Debug, Clone)]
pub struct VoltageDesign {
    /// The local model.
    pub local: LocalModel,
    /// The design model the controller was synthesised on: the paper's matrices at the chosen Ω
    /// with the chosen description's IQCs and multipliers (B2·Θ^{−1/2}, stacked C1, D2·Θ^{−1/2};
    /// [`Described::scaled`]).
    pub model: DesignModel,
    /// The weights.
    pub weights: Weights,
    /// The chosen scale of Ω.
    pub scale: f64,
    /// Ω at scale 1 (the paper's, or from the faults).
    pub polytope: Polytope,
    /// The simulated faults Ω came from (empty for the paper's Ω).
    pub fault_runs: Vec<FaultRun>,
    /// Every description's largest feasible scale (the study).
    pub descriptions: Vec<DescriptionResult>,
    /// The description the controller is designed with.
    pub description: String,
    /// Its IQCs at the chosen scale.
    pub described: Described,
    /// Its multipliers there.
    pub multipliers: Multipliers,
    /// The nonlinear states (rows of C̃1).
    pub nonlinear: Vec<usize>,
    /// The fractions of the largest feasible scale tried for a stable controller: (fraction,
    /// scale, spectral abscissa of Ac).
    pub fractions: Vec<(f64, f64, f64)>,
    /// The paper's conditions (one IQC, sampled α) along τ at the paper's Ω: which holds where.
    pub paper_conditions: ConditionMap,
    /// The minimax design.
    pub minimax: MinimaxDesign,
    /// Closed-loop modes of the full plant with the voltage controller only (configuration `vc`,
    /// the same for both orders).
    pub vc_only: Vec<Mode>,
}

/// A finished design of one order.
#[derive(Debug, Clone)]
pub struct Design {
    /// The order.
    pub order: DesignOrder,
    /// The voltage controller.
    pub vc: VoltageDesign,
    /// The PSS.
    pub pss: LeadLagPss,
    /// The tuning, if tuned.
    pub tuning: Option<PssTuning>,
    /// Closed-loop modes of the full plant with both controllers (configuration `designed` or
    /// `design-b`).
    pub closed_loop: Vec<Mode>,
}

/// Magnitude below which an eigenvalue counts as one of the structural zeros (the angle reference
/// and the uniform frequency drift of a system with constant Pm and D = 0: a double zero that the
/// finite-difference linearisation splits into ±√ε ≈ ±1e-3).
pub const ZERO_MODE_TOLERANCE: f64 = 5e-3;

/// The paper's design model of the local unit without its uncertainty output (A, B1 at x0, B2 of
/// eq 15, C2 = e_Vtrᵀ, D2 = d·e1ᵀ; C1 is set by the description) and the weights.
pub fn base_model(local: &LocalModel, settings: &DesignSettings) -> (DesignModel, Weights) {
    let n = local.n();
    let x0 = local.x0();
    let j0 = local.jacobian(&x0);
    let mut c2 = DMatrix::zeros(1, n);
    c2[(0, idx::VTR)] = 1.0;
    let mut d2 = DMatrix::zeros(1, n);
    d2[(0, idx::DELTA)] = settings.d2;
    let r = if settings.r_diag.is_empty() {
        DMatrix::identity(n, n)
    } else {
        DMatrix::from_diagonal(&nalgebra::DVector::from_vec(settings.r_diag.clone()))
    };
    (
        DesignModel {
            a: DMatrix::from_fn(n, n, |r, c| j0[r][c]),
            b1: DMatrix::from_column_slice(n, 1, &local.input_column()),
            b2: uncertainty_input(local),
            c1: DMatrix::zeros(1, n),
            c2,
            d2,
        },
        Weights {
            r,
            g: DMatrix::from_element(1, 1, settings.g),
        },
    )
}

/// The paper's single-IQC model and the sampled bound at one polytope scale (the matrix reading
/// of docs/model.md §P4, W from the grid and compass search): what the design was before descriptions.
pub fn model_at(
    local: &LocalModel,
    settings: &DesignSettings,
    scale: f64,
) -> (DesignModel, Weights, Bound) {
    let (mut model, weights) = base_model(local, settings);
    let n = local.n();
    let b2_pinv = DMatrix::from_fn(n, n, |r, c| {
        if r == c && model.b2[(r, r)] != 0.0 {
            1.0 / model.b2[(r, r)]
        } else {
            0.0
        }
    });
    let half = settings.polytope.half_widths(n, scale);
    let jac = |x: &[f64]| local.jacobian(x);
    let bound = cauchy_remainder_bound(&jac, &local.x0(), &half, &b2_pinv, &settings.bound);
    model.c1 = &bound.c1_tilde * bound.alpha.sqrt();
    (model, weights, bound)
}

/// Ω from simulated faults ([`FaultPolytope`]) for generator `generator` (and its terminal motor).
pub fn fault_polytope(
    case: &Case,
    generator: u32,
    opts: &FaultPolytope,
) -> Result<(Polytope, Vec<FaultRun>), PipelineError> {
    use crate::power::disturbance::Scenario;
    use crate::power::plant::{PlantInputs, StepReport};
    if !(opts.margin.is_finite() && opts.margin > 0.0 && opts.stop > 0.0)
        || opts.scenarios.is_empty()
    {
        return Err(PipelineError::Settings(format!(
            "fault_polytope: margin and stop must be positive and scenarios not empty ({opts:?})"
        )));
    }
    let mut runs = Vec::new();
    for name in &opts.scenarios {
        let scenario = Scenario::named(name)
            .map_err(|e| PipelineError::Settings(format!("fault_polytope.scenarios: {e}")))?;
        let mut plant = Plant::new(case, &PlantConfig::new(opts.configuration))?;
        let names = plant.state_names().to_vec();
        let find = |s: &str| names.iter().position(|n| n == s);
        let g = format!("G{generator}");
        let bus = plant.local_unit(generator)?.bus;
        let ix = |s: &str| find(&format!("{g}.{s}"));
        let (d, w, e, v) = (ix("delta"), ix("omega"), ix("Eqp"), ix("Vtr"));
        let m = (
            find(&format!("IM{bus}.Edp")),
            find(&format!("IM{bus}.slip")),
        );
        // (index of δ, H) of every machine, for the centre of inertia.
        let gens: Vec<(usize, f64)> = plant
            .generator_numbers()
            .iter()
            .filter_map(|n| {
                let h = case.machines.iter().find(|mm| mm.generator == *n)?.h;
                Some((find(&format!("G{n}.delta"))?, h))
            })
            .collect();
        let local = |x: &[f64]| -> Vec<f64> {
            let (num, den) = gens
                .iter()
                .fold((0.0, 0.0), |(a, b), (k, h)| (a + h * x[*k], b + h));
            let coi = num / den;
            let mut y = vec![
                x[d.unwrap()] - coi,
                x[w.unwrap()],
                x[e.unwrap()],
                x[v.unwrap()],
            ];
            if let (Some(ed), Some(sl)) = m {
                let emf = nalgebra::Complex::new(x[ed], x[ed + 1]);
                y.extend([
                    math::arg(emf) - std::f64::consts::FRAC_PI_2 - coi,
                    x[sl],
                    math::abs(emf),
                ]);
            }
            y
        };
        let x0 = local(plant.state());
        let mut exc = vec![0.0f64; x0.len()];
        plant.schedule(&scenario)?;
        let u = PlantInputs::zeros(plant.generator_count());
        let (mut t, step) = (0.0, 0.01);
        let mut rode = true;
        while t < opts.stop - 1e-9 {
            match plant.step(t, step, &u)? {
                StepReport::Completed { time, .. } => t = time,
                StepReport::Terminated(_) => {
                    rode = false;
                    break;
                }
            }
            let y = local(plant.state());
            for (k, (a, b)) in y.iter().zip(&x0).enumerate() {
                let mut dv = a - b;
                if k == 0 || k == 4 {
                    dv = (dv + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
                        - std::f64::consts::PI;
                }
                exc[k] = exc[k].max(dv.abs());
            }
        }
        runs.push(FaultRun {
            scenario: name.clone(),
            rode_through: rode,
            excursion: exc,
        });
    }
    let kept: Vec<&FaultRun> = runs.iter().filter(|r| r.rode_through).collect();
    if kept.is_empty() {
        return Err(PipelineError::Settings(
            "fault_polytope: no scenario rode through, so no excursion bounds Ω".into(),
        ));
    }
    let n = kept[0].excursion.len();
    let mx: Vec<f64> = (0..n)
        .map(|k| kept.iter().map(|r| r.excursion[k]).fold(0.0, f64::max) * opts.margin)
        .collect();
    let at = |k: usize| mx.get(k).copied().unwrap_or(0.0);
    Ok((
        Polytope {
            delta_deg: at(0).to_degrees(),
            omega_pu: at(1),
            eqp_pu: at(2),
            vtr_pu: at(3),
            delta_m_deg: at(4).to_degrees(),
            slip_pu: at(5),
            em_pu: at(6),
        },
        runs,
    ))
}

/// B2 of paper eq 15 (diagonal), for 4 or 7 states.
pub fn uncertainty_input(local: &LocalModel) -> DMatrix<f64> {
    let u = &local.unit;
    let p = &u.machine;
    let mut d = vec![
        0.0,
        1.0 / (2.0 * p.h),
        (p.xd - p.xd_prime) / p.td0_prime,
        1.0 / u.exciter.tr,
    ];
    if let Some(m) = &u.motor {
        let dx = (m.c.xs - m.c.x_prime) / m.c.t_dom;
        d.extend([dx, 1.0 / (2.0 * m.c.hm), dx]);
    }
    DMatrix::from_diagonal(&nalgebra::DVector::from_vec(d))
}

/// What the polytope iteration does with the controller synthesised at one fraction of the edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FractionStep {
    /// Take it.
    Accept,
    /// Synthesise again with the certified α at this scale, and take that one if acceptable.
    Confirm,
    /// Try the next, smaller, fraction.
    Lower,
}

/// The iteration's rule: a controller is acceptable if it is stable (`abscissa` < 0) or stability
/// is not required (`stable_required` false, `polytope_search.stable_controller`); an acceptable
/// one is taken if its α is certified (`certified`) or the edge itself is not (`edge_certified`),
/// else it is confirmed with the certified α first; an unacceptable one lowers the fraction.
pub fn fraction_step(
    abscissa: f64,
    stable_required: bool,
    certified: bool,
    edge_certified: bool,
) -> FractionStep {
    let acceptable = abscissa < 0.0 || !stable_required;
    match (acceptable, certified || !edge_certified) {
        (false, _) => FractionStep::Lower,
        (true, true) => FractionStep::Accept,
        (true, false) => FractionStep::Confirm,
    }
}

/// The voltage controller: local model, bound, polytope iteration, minimax LQG.
pub fn voltage_design(
    case: &Case,
    settings: &DesignSettings,
) -> Result<VoltageDesign, PipelineError> {
    if settings
        .r_diag
        .iter()
        .any(|v| !(v.is_finite() && *v >= 0.0))
    {
        return Err(PipelineError::Settings(
            "r_diag: R must be positive semidefinite (every diagonal entry ≥ 0)".into(),
        ));
    }
    if !(settings.g.is_finite() && settings.g > 0.0) {
        return Err(PipelineError::Settings(format!(
            "g = {}: G must be positive definite",
            settings.g
        )));
    }
    if !(settings.d2.is_finite() && settings.d2 != 0.0) {
        return Err(PipelineError::Settings(format!(
            "d2 = {}: D2·D2ᵀ must be positive (d ≠ 0)",
            settings.d2
        )));
    }
    let plant = Plant::new(case, &settings.plant_config(Configuration::None))?;
    let local = LocalModel::new(plant.local_unit(settings.vc_generator)?);
    let (settings, fault_runs) = match settings.polytope_source {
        PolytopeSource::Paper => (settings.clone(), Vec::new()),
        PolytopeSource::Faults => {
            let (poly, runs) =
                fault_polytope(case, settings.vc_generator, &settings.fault_polytope)?;
            let mut s = settings.clone();
            s.polytope = poly;
            (s, runs)
        }
    };
    let settings = &settings;
    if !settings.r_diag.is_empty() && settings.r_diag.len() != local.n() {
        return Err(PipelineError::Settings(format!(
            "r_diag has {} entries, the design model {} states",
            settings.r_diag.len(),
            local.n()
        )));
    }
    let ps = &settings.polytope_search;
    if !(ps.shrink_to > 0.0
        && ps.shrink_to <= 1.0
        && ps.enlarge_up_to >= 1.0
        && ps.design_fraction > 0.0
        && ps.design_fraction <= 1.0
        && ps.fraction_step > 0.0
        && ps.fraction_step < 1.0
        && ps.min_fraction > 0.0)
    {
        return Err(PipelineError::Settings(format!(
            "polytope_search: need 0 < shrink_to ≤ 1 ≤ enlarge_up_to and 0 < design_fraction ≤ 1, got {ps:?}"
        )));
    }
    let us = &settings.uncertainty;
    if us.descriptions.is_empty() {
        return Err(PipelineError::Settings(
            "uncertainty.descriptions: at least one description".into(),
        ));
    }
    let (base, weights) = base_model(&local, settings);
    let remainder = LocalRemainder(&local);
    let setting = Setting {
        model: &remainder,
        states: local.state_names(),
        x0: local.x0(),
        half: settings.polytope.half_widths(local.n(), 1.0),
        base,
        weights: weights.clone(),
        measured: idx::VTR,
        bound: settings.bound.clone(),
    };
    // Every description on its own thread (each with its own bound cache: their edges lie at
    // different scales, so there is little to share).
    let results: Vec<DescriptionResult> = crate::parallel::map(&us.descriptions, |spec| {
        let mut cache = BoundCache::new(&setting, us.certify_options.clone());
        largest_scale(&mut cache, spec, us, ps.shrink_to, ps.enlarge_up_to)
    });
    let chosen = feasibility::chosen(&results, &us.design_with).map_err(|reason| {
        PipelineError::Infeasible {
            scale: ps.shrink_to,
            source: MinimaxError::Infeasible { reason },
        }
    })?;
    let edge = chosen.largest.clone().expect("chosen has a feasible scale");
    let mut cache = BoundCache::new(&setting, us.certify_options.clone());
    // The controller at one evaluation: the scaled model, the τ line search (over a range that
    // holds the τ the multiplier search found) or the most robust τ.
    let synthesise = |e: &feasibility::Evaluation, cache: &mut BoundCache| {
        let described = cache
            .describe(&chosen.spec, e.scale, e.certified)
            .map_err(PipelineError::Settings)?;
        let model = described.scaled(&e.multipliers.theta);
        let t = e.multipliers.tau;
        let tau_opts = MinimaxOptions {
            tau_min: settings.tau.tau_min.min(t * 1e-3),
            tau_max: settings.tau.tau_max.max(t * 1e3),
            ..settings.tau.clone()
        };
        let minimax = match settings.tau_choice {
            TauChoice::LeastCost => minimax_lqg::optimise(&model, &weights, &tau_opts),
            TauChoice::MostRobust => minimax_lqg::at_tau(&model, &weights, &tau_opts, t),
        }
        .map_err(|source| PipelineError::Infeasible {
            scale: e.scale,
            source,
        })?;
        Ok::<_, PipelineError>((described, model, minimax))
    };
    let controller_abscissa =
        |m: &MinimaxDesign| super::care::spectral_abscissa(&m.ac).unwrap_or(f64::INFINITY);
    // From design_fraction of the edge down by fraction_step until the controller is stable
    // (with the sampled α, cheap), then once more with the certified α at that scale.
    let mut fraction = ps.design_fraction;
    let mut fractions_tried = Vec::new();
    let (best, described, model, minimax) = loop {
        let certified = edge.certified && fraction == 1.0;
        let e = if fraction == 1.0 {
            edge.clone()
        } else {
            feasibility::evaluate(
                &mut cache,
                &chosen.spec,
                edge.scale * fraction,
                false,
                &us.multipliers,
                Some(&edge.multipliers),
            )
            .map_err(PipelineError::Settings)?
        };
        let (d, m, mm) = synthesise(&e, &mut cache)?;
        let abscissa = controller_abscissa(&mm);
        fractions_tried.push((fraction, e.scale, abscissa));
        match fraction_step(abscissa, ps.stable_controller, certified, edge.certified) {
            FractionStep::Accept => break (e, d, m, mm),
            FractionStep::Lower => {}
            FractionStep::Confirm => {
                // Confirm with the certified α at this scale.
                let ec = feasibility::evaluate(
                    &mut cache,
                    &chosen.spec,
                    e.scale,
                    true,
                    &us.multipliers,
                    Some(&e.multipliers),
                )
                .map_err(PipelineError::Settings)?;
                if ec.feasible() {
                    let (d, m, mm) = synthesise(&ec, &mut cache)?;
                    let abscissa = controller_abscissa(&mm);
                    fractions_tried.push((fraction, ec.scale, abscissa));
                    if fraction_step(abscissa, ps.stable_controller, true, edge.certified)
                        == FractionStep::Accept
                    {
                        break (ec, d, m, mm);
                    }
                }
            }
        }
        fraction *= ps.fraction_step;
        if fraction < ps.min_fraction {
            return Err(PipelineError::Settings(format!(
                "no stable controller down to {} of the largest feasible scale {:.4} of '{}' \
                 (tried: {fractions_tried:?}); set polytope_search.stable_controller = false to \
                 accept an unstable one",
                ps.min_fraction, edge.scale, chosen.spec.name
            )));
        }
    };
    let nonlinear = cache.nonlinear(best.scale);
    // The paper's description at the paper's Ω, condition by condition along τ.
    let paper_spec = DescriptionSpec {
        name: "paper".into(),
        reading: iqc::Reading::Matrix,
        grouping: iqc::Grouping::One,
        shape: iqc::Shape::Uniform,
    };
    let paper = cache
        .describe(&paper_spec, 1.0, false)
        .map_err(PipelineError::Settings)?;
    let paper_problem = minimax_lqg::Problem::new(&paper.scaled(&[1.0]), &weights)
        .map_err(|e| PipelineError::Settings(e.to_string()))?;
    let paper_conditions = condition_map(
        &paper_problem,
        &MinimaxOptions {
            tau_min: us.multipliers.tau_range[0],
            tau_max: us.multipliers.tau_range[1],
            ..settings.tau.clone()
        },
    );
    let mut vd = VoltageDesign {
        polytope: settings.polytope.clone(),
        fault_runs,
        local,
        model,
        weights,
        scale: best.scale,
        description: chosen.spec.name.clone(),
        descriptions: results.clone(),
        described,
        multipliers: best.multipliers,
        nonlinear,
        fractions: fractions_tried,
        paper_conditions,
        minimax,
        vc_only: Vec::new(),
    };
    vd.vc_only = plant_modes(
        case,
        Configuration::Vc,
        &supplementary(&vd, &LeadLagPss::default(), settings),
    )?;
    Ok(vd)
}

impl VoltageDesign {
    /// The controller as the plant's linear voltage controller.
    pub fn controller(&self, vc_limits: [f64; 2]) -> LinearVoltageController {
        let m = &self.minimax;
        LinearVoltageController {
            ac: rows_of(&m.ac),
            bc: m.bc.column(0).iter().copied().collect(),
            cc: m.cc.row(0).iter().copied().collect(),
            vc_min: vc_limits[0],
            vc_max: vc_limits[1],
        }
    }
}

/// Both controllers for the plant.
pub fn supplementary(
    vc: &VoltageDesign,
    pss: &LeadLagPss,
    settings: &DesignSettings,
) -> Supplementary {
    Supplementary {
        vc_generator: settings.vc_generator,
        voltage_controller: vc.controller(settings.vc_limits),
        pss_generator: settings.pss_generator,
        pss: pss.clone(),
        enhanced: None,
    }
}

/// The modes of the full plant under a designed configuration.
pub fn plant_modes(
    case: &Case,
    configuration: Configuration,
    sup: &Supplementary,
) -> Result<Vec<Mode>, PipelineError> {
    let mut cfg = PlantConfig::new(configuration);
    cfg.supplementary = Some(sup.clone());
    let mut plant = Plant::new(case, &cfg)?;
    let j = plant.linearise(1e-6)?;
    Ok(modal::modes(&j, &plant.linear_state_names(), 5)?)
}

/// The design of one order, given the voltage controller.
pub fn finish(
    case: &Case,
    vc: VoltageDesign,
    order: DesignOrder,
    settings: &DesignSettings,
) -> Result<Design, PipelineError> {
    let (pss, tuning) = match settings.pss {
        PssChoice::Paper => (LeadLagPss::default(), None),
        PssChoice::Tuned => {
            let base = match order {
                DesignOrder::A => {
                    let mut c = settings.plant_config(Configuration::Vc);
                    c.supplementary = Some(supplementary(&vc, &LeadLagPss::default(), settings));
                    c
                }
                DesignOrder::B => settings.plant_config(Configuration::None),
            };
            let t =
                pss_tuning::tune_pss(case, &base, settings.pss_generator, &settings.pss_tuning)?;
            (t.pss.clone(), Some(t))
        }
    };
    let sup = supplementary(&vc, &pss, settings);
    let config = match order {
        DesignOrder::A => Configuration::Designed,
        DesignOrder::B => Configuration::DesignB,
    };
    let closed_loop = plant_modes(case, config, &sup)?;
    Ok(Design {
        order,
        vc,
        pss,
        tuning,
        closed_loop,
    })
}

/// The whole pipeline for one order.
pub fn design(
    case: &Case,
    settings: &DesignSettings,
    order: DesignOrder,
) -> Result<Design, PipelineError> {
    let vc = voltage_design(case, settings)?;
    finish(case, vc, order, settings)
}

/// The enhanced controller of a voltage design, with the PSS tuned with it in the loop.
#[derive(Debug, Clone)]
pub struct EnhancedOutcome {
    /// The synthesis.
    pub design: EnhancedDesign,
    /// The PSS (tuned on the plant of configuration `enhanced`, or the paper's).
    pub pss: LeadLagPss,
    /// The tuning, if tuned.
    pub tuning: Option<PssTuning>,
    /// Closed-loop modes of the full plant in configuration `enhanced` (the controller's
    /// continuous-time linear part closed around the plant).
    pub closed_loop: Vec<Mode>,
}

impl EnhancedOutcome {
    /// Write it into a design file: the `enhanced` section (what the controller FMU runs) and its
    /// record `enhanced_design` (the augmented model, weights, τ search, modes, PSS tuning).
    pub fn add_to(&self, file: &mut DesignFile, settings: &DesignSettings) {
        let d = &self.design;
        let m = &d.minimax;
        file.enhanced = Some(EnhancedSection {
            controller: d.params.clone(),
            pss: self.pss.clone(),
        });
        let (right, osc) = dominant(&self.closed_loop);
        let modes: Vec<&Mode> = nonzero(&self.closed_loop).into_iter().take(12).collect();
        file.extra.insert(
            "enhanced_design".into(),
            json!({
                "settings": settings.enhanced,
                "design_model": {
                    "A": rows_of(&d.model.a), "B1": rows_of(&d.model.b1), "B2": rows_of(&d.model.b2),
                    "C1": rows_of(&d.model.c1), "C2": rows_of(&d.model.c2), "D2": rows_of(&d.model.d2),
                    "note": "Design A's scaled model with the regulator u = -kp·y + v closed and the integral z = ∫y dt added (states [x, z], outputs [y, z], two more ξ columns for z)",
                },
                "weights": {"R": rows_of(&d.weights.r), "G": rows_of(&d.weights.g)},
                "tau": m.tau, "v_tau": m.v_tau, "tau_interval": m.tau_interval, "rho_xy": m.rho_xy,
                "design_model_closed_loop_abscissa": m.closed_loop_abscissa,
                "controller_abscissa": d.controller_abscissa,
                "closed_loop_modes": {"configuration": "enhanced", "modes": modes,
                                      "dominant": {"rightmost": right, "rightmost_oscillatory": osc}},
                "pss_tuning": self.tuning,
            }),
        );
    }

    /// The controllers for the plant.
    pub fn controllers(&self) -> Enhanced {
        Enhanced {
            controller: self.design.params.clone(),
            pss: self.pss.clone(),
        }
    }
}

/// The enhanced controller on the voltage design `vc` ([`enhanced::synthesise`]), then the PSS
/// tuned with it in the loop (as Design A's), then the closed loop's modes.
pub fn finish_enhanced(
    case: &Case,
    vc: &VoltageDesign,
    settings: &DesignSettings,
) -> Result<EnhancedOutcome, PipelineError> {
    let design = enhanced::synthesise(vc, &settings.enhanced, &settings.tau)?;
    let with = |pss: &LeadLagPss| {
        let mut sup = supplementary(vc, pss, settings);
        sup.enhanced = Some(Enhanced {
            controller: design.params.clone(),
            pss: pss.clone(),
        });
        sup
    };
    let (pss, tuning) = match settings.pss {
        PssChoice::Paper => (LeadLagPss::default(), None),
        PssChoice::Tuned => {
            let mut base = settings.plant_config(Configuration::Enhanced);
            base.supplementary = Some(with(&LeadLagPss::default()));
            let t =
                pss_tuning::tune_pss(case, &base, settings.pss_generator, &settings.pss_tuning)?;
            (t.pss.clone(), Some(t))
        }
    };
    let closed_loop = plant_modes(case, Configuration::Enhanced, &with(&pss))?;
    Ok(EnhancedOutcome {
        design,
        pss,
        tuning,
        closed_loop,
    })
}

/// Modes without the structural zeros, rightmost first.
pub fn nonzero(modes: &[Mode]) -> Vec<&Mode> {
    modes
        .iter()
        .filter(|m| m.magnitude() >= ZERO_MODE_TOLERANCE)
        .collect()
}

/// The dominant modes: the rightmost mode and the rightmost oscillatory one (structural zeros
/// excluded).
pub fn dominant(modes: &[Mode]) -> (Option<ModeSummary>, Option<ModeSummary>) {
    let nz = nonzero(modes);
    let right = nz
        .iter()
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .map(|m| ModeSummary::from(*m));
    let osc = nz
        .iter()
        .filter(|m| m.im > 0.0)
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .map(|m| ModeSummary::from(*m));
    (right, osc)
}

impl Design {
    /// The design file (docs/model.md §Product keys, plus the pipeline's record).
    pub fn to_file(&self, case_name: &str, settings: &DesignSettings) -> DesignFile {
        let vc = &self.vc;
        let m = &vc.minimax;
        let ctrl = vc.controller(settings.vc_limits);
        let modes_json = |ms: &[Mode]| {
            serde_json::to_value(
                ms.iter()
                    .filter(|m| m.magnitude() >= ZERO_MODE_TOLERANCE)
                    .take(12)
                    .collect::<Vec<_>>(),
            )
            .expect("modes serialise")
        };
        let (right, osc) = dominant(&self.closed_loop);
        let paper = match self.order {
            DesignOrder::A => json!({"re": -0.51, "im": 0.326}),
            DesignOrder::B => json!({"re": -0.0091, "im": 3.04}),
        };
        let mut extra = serde_json::Map::new();
        let mut put = |k: &str, v: serde_json::Value| {
            extra.insert(k.to_string(), v);
        };
        put(
            "design_order",
            json!(match self.order {
                DesignOrder::A => "A",
                DesignOrder::B => "B",
            }),
        );
        let names = vc.local.state_names();
        let row_names = |rows: &[usize]| rows.iter().map(|&i| names[i].clone()).collect::<Vec<_>>();
        let channels_json = |chs: &[iqc::Channel]| {
            chs.iter()
                .map(|c| {
                    json!({"name": c.name, "rows": row_names(&c.rows), "shape": c.shape,
                           "alpha": c.alpha, "alpha_lower": c.alpha_lower, "alpha_upper": c.alpha_upper})
                })
                .collect::<Vec<_>>()
        };
        let eval_json = |e: &feasibility::Evaluation| {
            json!({"scale": e.scale, "certified": e.certified, "gamma": e.multipliers.gamma,
                   "gamma_x": e.multipliers.gamma_x, "gamma_y": e.multipliers.gamma_y,
                   "tau": e.multipliers.tau, "theta": e.multipliers.theta,
                   "channels": channels_json(&e.channels)})
        };
        put(
            "design_model",
            json!({
                "states": names,
                "A": rows_of(&vc.model.a), "B1": rows_of(&vc.model.b1), "B2": rows_of(&vc.model.b2),
                "C1": rows_of(&vc.model.c1), "C2": rows_of(&vc.model.c2), "D2": rows_of(&vc.model.d2),
                "B2_paper": rows_of(&vc.described.base.b2), "D2_paper": rows_of(&vc.described.base.d2),
                "C1_tilde": rows_of(&vc.described.c1_tilde),
                "note": "B2, C1, D2 are the matrices the controller was synthesised on: the paper's (B2_paper, D2_paper) with the description's IQCs and multipliers (B2·Θ^(-1/2), C1 stacked per channel, D2·Θ^(-1/2)); with one IQC they are the paper's",
                "thevenin": {"v_re": vc.local.unit.thevenin.v.re, "v_im": vc.local.unit.thevenin.v.im,
                             "z_re": vc.local.unit.thevenin.z.re, "z_im": vc.local.unit.thevenin.z.im},
                "x0": vc.local.x0(),
            }),
        );
        put(
            "weights",
            json!({"R": rows_of(&vc.weights.r), "G": rows_of(&vc.weights.g), "d2": settings.d2}),
        );
        put(
            "polytope",
            json!({
                "source": settings.polytope_source,
                "half_widths": vc.polytope, "scale": vc.scale,
                "half_widths_state_units": vc.polytope.half_widths(vc.local.n(), vc.scale),
                "fault_runs": vc.fault_runs,
                "search": settings.polytope_search,
                "largest_feasible_scale": vc.descriptions.iter().find(|r| r.spec.name == vc.description)
                    .and_then(|r| r.largest.as_ref()).map(|e| e.scale),
                "fractions_tried": vc.fractions.iter().map(|(f, s, a)| json!({"fraction": f, "scale": s, "controller_abscissa": a})).collect::<Vec<_>>(),
            }),
        );
        // The paper's reading at the paper's Ω, beside the paper's 0.925.
        let paper_full = vc
            .descriptions
            .iter()
            .find(|r| r.spec.name == "paper")
            .map(|r| &r.at_full);
        let alpha_of = |certified: bool| {
            paper_full
                .and_then(|f| f.iter().find(|e| e.certified == certified))
                .map(|e| e.channels[0].alpha)
        };
        put("alpha", json!(alpha_of(false)));
        put("alpha_upper", json!(alpha_of(true)));
        put("alpha_paper", json!(0.925));
        let descriptions: Vec<serde_json::Value> = vc
            .descriptions
            .iter()
            .map(|r| {
                json!({
                    "name": r.spec.name, "reading": r.spec.reading, "grouping": r.spec.grouping,
                    "shape": r.spec.shape,
                    "largest": r.largest.as_ref().map(eval_json),
                    "infeasible_above": r.infeasible_above.as_ref().map(eval_json),
                    "at_paper_omega": r.at_full.iter().map(eval_json).collect::<Vec<_>>(),
                    "steps": r.steps, "failure": r.failure,
                })
            })
            .collect();
        put(
            "uncertainty",
            json!({
                "design_with": settings.uncertainty.design_with,
                "description": vc.description,
                "certified": settings.uncertainty.certify,
                "nonlinear_states": row_names(&vc.nonlinear),
                "channels": channels_json(&vc.described.channels),
                "multipliers": vc.multipliers,
                "descriptions": descriptions,
                "paper_conditions_at_paper_omega": vc.paper_conditions,
            }),
        );
        put("tau_interval", json!([m.tau_interval.0, m.tau_interval.1]));
        put("tau", json!(m.tau));
        put("v_tau", json!(m.v_tau));
        put("X", json!(rows_of(&m.x)));
        put("Y", json!(rows_of(&m.y)));
        put("rho_xy", json!(m.rho_xy));
        put("riccati_residuals", json!([m.residuals.0, m.residuals.1]));
        put(
            "design_model_closed_loop_abscissa",
            json!(m.closed_loop_abscissa),
        );
        put("tau_solves", json!(m.solves));
        put(
            "pss_tuning",
            serde_json::to_value(&self.tuning).expect("tuning"),
        );
        put(
            "closed_loop_modes",
            json!({
                "configuration": match self.order { DesignOrder::A => "designed", DesignOrder::B => "design-b" },
                "modes": modes_json(&self.closed_loop),
                "dominant": {"rightmost": right, "rightmost_oscillatory": osc, "paper": paper},
                "vc_only": modes_json(&vc.vc_only),
            }),
        );
        put(
            "settings",
            serde_json::to_value(settings).expect("settings"),
        );
        DesignFile {
            case: case_name.to_string(),
            vc_generator: format!("G{}", settings.vc_generator),
            pss_generator: format!("G{}", settings.pss_generator),
            vtr0: vc.local.unit.vtr0,
            order: ctrl.ac.len(),
            controller: ControllerMatrices {
                Ac: ctrl.ac.clone(),
                Bc: VectorOrRows::Flat(ctrl.bc.clone()),
                Cc: VectorOrRows::Flat(ctrl.cc.clone()),
            },
            vc_limits: settings.vc_limits,
            pss: self.pss.clone(),
            enhanced: None,
            note: Some(format!(
                "Computed by gridfmu design (order {:?}) from case {case_name}: minimax LQG voltage controller on G{} (uncertainty description '{}', {} IQC(s), polytope scale {:.4}, tau* = {:.5e}), PSS on G{} ({}).",
                self.order,
                settings.vc_generator,
                vc.description,
                vc.described.k(),
                vc.scale,
                m.tau,
                settings.pss_generator,
                match settings.pss {
                    PssChoice::Tuned => "tuned by phase compensation",
                    PssChoice::Paper => "the paper's constants",
                }
            )),
            extra,
        }
    }
}

/// The designed controllers of a design file, for the plant (configurations `vc`, `designed`,
/// `design-b`).
pub fn supplementary_from_file(file: &DesignFile) -> Result<Supplementary, String> {
    let num = |s: &str| {
        s.trim_start_matches('G')
            .parse::<u32>()
            .map_err(|_| format!("generator name '{s}' is not G<number>"))
    };
    let c = file.controller().map_err(|e| e.to_string())?;
    Ok(Supplementary {
        vc_generator: num(&file.vc_generator)?,
        voltage_controller: LinearVoltageController {
            ac: rows_of(&c.vc.a),
            bc: c.vc.b.iter().copied().collect(),
            cc: c.vc.c.iter().copied().collect(),
            vc_min: file.vc_limits[0],
            vc_max: file.vc_limits[1],
        },
        pss_generator: num(&file.pss_generator)?,
        pss: file.pss.clone(),
        enhanced: file.enhanced.as_ref().map(|e| Enhanced {
            controller: e.controller.clone(),
            pss: e.pss.clone(),
        }),
    })
}

/// The local unit's model for the remainder bounds: f(x, u0) with u0 = 0 (Vc at its operating
/// value), in `f64`, intervals and dual numbers over intervals.
pub struct LocalRemainder<'a>(pub &'a LocalModel);

impl crate::control::remainder::RemainderModel for LocalRemainder<'_> {
    fn n(&self) -> usize {
        self.0.n()
    }
    fn f(&self, x: &[f64]) -> Vec<f64> {
        self.0.rhs(x, 0.0)
    }
    fn jacobian(&self, x: &[f64]) -> Vec<Vec<f64>> {
        self.0.jacobian(x)
    }
    fn f_enclosure(&self, x: &[Interval]) -> Vec<Interval> {
        self.0.rhs_in(x, Interval::point(0.0))
    }
    fn jacobian_enclosure(&self, x: &[Interval]) -> Vec<Vec<Interval>> {
        let n = x.len();
        let d: Vec<Dual<Interval, 7>> = x
            .iter()
            .enumerate()
            .map(|(k, v)| Dual::variable(*v, k))
            .collect();
        self.0
            .rhs_in(&d, Dual::constant(Interval::point(0.0)))
            .iter()
            .map(|r| r.d[..n].to_vec())
            .collect()
    }
    fn hessian_enclosure(
        &self,
        x: &[Interval],
        seeds: &[usize],
    ) -> Option<crate::control::remainder::Hessians> {
        const S: usize = 4;
        if seeds.len() > S {
            return None;
        }
        type Inner = Dual<Interval, S>;
        let d: Vec<Dual<Inner, S>> = x
            .iter()
            .enumerate()
            .map(|(k, v)| match seeds.iter().position(|&s| s == k) {
                Some(i) => {
                    let mut o = Dual::constant(Inner::variable(*v, i));
                    o.d[i] = Inner::constant(Interval::point(1.0));
                    o
                }
                None => Dual::constant(Inner::constant(*v)),
            })
            .collect();
        let f = self
            .0
            .rhs_in(&d, Dual::constant(Inner::constant(Interval::point(0.0))));
        Some(
            f.iter()
                .map(|r| {
                    (0..seeds.len())
                        .map(|i| r.d[i].d[..seeds.len()].to_vec())
                        .collect()
                })
                .collect(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `polytope_search.stable_controller = false` accepts an unstable controller at any fraction
    /// of the edge; before, below the edge (`design_fraction` < 1 with a certified edge) an
    /// unstable controller always lowered the fraction.
    #[test]
    fn an_unstable_controller_is_taken_when_stability_is_not_required() {
        use FractionStep::*;
        // Below the edge (α sampled) with a certified edge: confirm with the certified α.
        assert_eq!(fraction_step(0.5, false, false, true), Confirm);
        // … and with the certified α: take it.
        assert_eq!(fraction_step(0.5, false, true, true), Accept);
        // Stability required: an unstable one lowers the fraction, a stable one is confirmed.
        assert_eq!(fraction_step(0.5, true, false, true), Lower);
        assert_eq!(fraction_step(-0.5, true, false, true), Confirm);
        assert_eq!(fraction_step(-0.5, true, true, true), Accept);
        // An edge that is not certified needs no confirmation.
        assert_eq!(fraction_step(0.5, false, false, false), Accept);
        assert_eq!(fraction_step(-0.5, true, false, false), Accept);
        assert_eq!(
            fraction_step(0.0, true, true, true),
            Lower,
            "Hurwitz means < 0"
        );
    }
}
