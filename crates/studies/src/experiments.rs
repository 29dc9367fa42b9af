//! The paper's experiments (docs/model.md §P7, Figs. 5–12) run through the exported FMUs by
//! gridfmu's master: per experiment two configurations, their figures of merit and whether the
//! paper's claim holds by them; the designed pair against conventional excitation; the
//! communication-step study. Data only: the command line writes the CSVs, figures and text.
//!
//! Figures of merit (`crates/models/src/control/metrics.rs`; definitions and reasons in
//! docs/experiments.md): disturbance at t0 = 1 s; settling within ±2 % of the final value; the
//! damping ratio ζ of the dominant oscillation (0.1–3 Hz) by the logarithmic decrement of its
//! swings after 1.5 s; G2's first swing max |δ2(t) − δ2(t0)| over 1 s ≤ t < 3 s.

use std::path::Path;

use gridfmu_host::master::{Ordering, RunEnd};
use gridfmu_host::ssp::SspSystem;
use gridfmu_models::control::metrics::{ResponseMetrics, response_metrics};
use gridfmu_models::power::case::Case;
use gridfmu_models::power::disturbance::{Disturbance, Scenario};
use gridfmu_models::power::plant::Configuration;

use crate::error::StudyError;
use crate::pairs::{Controllers, RunResult, export_plant, run, ssp_system};

/// One of the paper's experiments.
#[derive(Debug, Clone, Copy)]
pub struct PaperExperiment {
    /// The paper's figures.
    pub figures: &'static str,
    /// Scenario name (docs/model.md §Product).
    pub scenario: &'static str,
    /// The two configurations compared (the first is the project's designed one).
    pub configs: [Configuration; 2],
    /// The voltage shown (`G4.Vt` or `G2.Vt`).
    pub voltage: &'static str,
    /// The power shown (`G4.P` in MW, or `G2.Q` in Mvar).
    pub power: &'static str,
    /// The paper's finding.
    pub claim: &'static str,
    /// The paper's figure numbers of the voltage and the power (or angle) plot.
    pub figure_numbers: [u32; 2],
}

/// The four experiments of docs/model.md §P7.
pub const EXPERIMENTS: [PaperExperiment; 4] = [
    PaperExperiment {
        figures: "Figs. 5–6",
        scenario: "line16-19-3ph",
        configs: [Configuration::Designed, Configuration::Vc],
        voltage: "G4.Vt",
        power: "G4.P",
        claim: "the PSS improves the voltage response through better damping",
        figure_numbers: [5, 6],
    },
    PaperExperiment {
        figures: "Figs. 7–8",
        scenario: "line5-6-2lg",
        configs: [Configuration::Designed, Configuration::Vc],
        voltage: "G2.Vt",
        power: "G2.Q",
        claim: "the PSS hardly affects the voltage controller; the unsymmetrical fault is stabilised",
        figure_numbers: [7, 8],
    },
    PaperExperiment {
        figures: "Figs. 9–10",
        scenario: "bus20-load-step",
        configs: [Configuration::Designed, Configuration::DesignB],
        voltage: "G4.Vt",
        power: "G4.P",
        claim: "Design B: Vt dips to about 0.75 pu and P oscillates for over 20 s; Design A: well damped, narrow range",
        figure_numbers: [9, 10],
    },
    PaperExperiment {
        figures: "Figs. 11–12",
        scenario: "bus20-3ph",
        configs: [Configuration::Designed, Configuration::Baseline],
        voltage: "G4.Vt",
        power: "G2.delta",
        claim: "the designed controllers beat ESAC1A + IEEEST: faster voltage recovery, better damping, settling and overshoot",
        figure_numbers: [11, 12],
    },
];

/// Design B's voltage minimum in the paper's load step (pu; docs/model.md §P7, Figs. 9–10).
pub const PAPER_DESIGN_B_DIP: f64 = 0.75;

/// The disturbance time of every experiment (s).
const T0: f64 = 1.0;
/// Settling band (±2 %).
const BAND: f64 = 0.02;
/// The oscillation is fitted from this time (s).
const T_FIT: f64 = 1.5;

/// Figures of one run of an experiment.
#[derive(Debug, Clone)]
pub struct RunFigures {
    /// Voltage figures.
    pub voltage: ResponseMetrics,
    /// Power (or angle) figures.
    pub power: ResponseMetrics,
    /// First-swing angle of G2 from the centre of inertia (largest |Δδ2| in the 2 s after the
    /// disturbance) (degrees).
    pub first_swing_deg: f64,
}

/// The figures of a run; `None` if the record is too short (under 10 points).
pub fn figures(e: &PaperExperiment, r: &RunResult) -> Option<RunFigures> {
    let t = r.rec.column("time")?;
    if t.len() < 10 {
        return None;
    }
    let v = r.signal(e.voltage);
    let p = r.signal(e.power);
    let voltage = response_metrics(&t, &v, T0, BAND, 0.0, T_FIT);
    // The settling floor: 0.01 rad for an angle, 5 MW (Mvar) for a power.
    let floor = if e.power.ends_with("delta") {
        0.01
    } else {
        5.0
    };
    let power = response_metrics(&t, &p, T0, BAND, floor, T_FIT);
    let d2 = r.signal("G2.delta");
    let k0 = t.partition_point(|&x| x < T0).max(1) - 1;
    let k1 = t.partition_point(|&x| x < T0 + 2.0);
    let first_swing_deg = d2[k0..k1.min(d2.len())]
        .iter()
        .fold(0.0f64, |m, x| m.max((x - d2[k0]).abs()))
        .to_degrees();
    Some(RunFigures {
        voltage,
        power,
        first_swing_deg,
    })
}

/// What every experiment run needs: the case, the controller FMUs, the library to package, the
/// output folder and the communication step (s).
#[derive(Clone, Copy)]
pub struct RunContext<'a> {
    /// The case of the plant FMUs.
    pub case: &'a Case,
    /// The controller FMUs.
    pub ctrls: &'a Controllers,
    /// libgridfmu_models.so.
    pub lib: &'a Path,
    /// Output folder (the plant FMUs go to its `fmus/`).
    pub out: &'a Path,
    /// Communication step (s).
    pub step: f64,
}

impl RunContext<'_> {
    /// Export the plant FMU of `scenario` in `config` into `fmus/<folder>` and run it with its
    /// controller (Gauss–Seidel, the scenario's stop time, the context's step).
    fn export_and_run(
        &self,
        config: Configuration,
        scenario: &Scenario,
        folder: &str,
    ) -> Result<(std::path::PathBuf, RunResult), StudyError> {
        let dir = self.out.join("fmus").join(folder);
        let plant = export_plant(self.case, config, scenario, self.lib, &dir)?;
        let r = run(
            &plant,
            config,
            self.ctrls,
            scenario.default_stop,
            self.step,
            Ordering::GaussSeidel,
        )?;
        Ok((dir, r))
    }
}

/// The scenario with every fault cleared `duration` seconds after it starts.
pub fn with_clearing(scenario: &Scenario, duration: f64) -> Scenario {
    let mut s = scenario.clone();
    for d in &mut s.disturbances {
        match d {
            Disturbance::BusFault { at, clear_at, .. }
            | Disturbance::LineFault { at, clear_at, .. } => *clear_at = *at + duration,
            _ => {}
        }
    }
    s.name = format!("{}-cleared-{:.0}ms", scenario.name, duration * 1e3);
    s
}

/// The fault duration of a scenario (its first fault's), if it has a fault.
pub fn fault_duration(scenario: &Scenario) -> Option<f64> {
    scenario.disturbances.iter().find_map(|d| match d {
        Disturbance::BusFault { at, clear_at, .. }
        | Disturbance::LineFault { at, clear_at, .. } => Some(clear_at - at),
        _ => None,
    })
}

/// For an experiment whose paper clearing time loses synchronism: the longest fault duration on
/// a `grid` (s) below the paper's at which both configurations ride through (runs through the
/// FMUs at the context's step, Gauss–Seidel), down to `grid`; `None` if there is none.
pub fn survivable_clearing(
    e: &PaperExperiment,
    cx: &RunContext,
    grid: f64,
) -> Result<Option<f64>, StudyError> {
    let base = Scenario::named(e.scenario)?;
    let Some(paper) = fault_duration(&base) else {
        return Ok(None);
    };
    let mut k = ((paper - 1e-9) / grid).floor() as usize;
    while k >= 1 {
        let d = k as f64 * grid;
        let sc = with_clearing(&base, d);
        let mut all = true;
        for &c in &e.configs {
            let (dir, r) = cx.export_and_run(c, &sc, &format!("{}-{c}", sc.name))?;
            let _ = std::fs::remove_dir_all(&dir);
            if !r.completed() {
                all = false;
                break;
            }
        }
        if all {
            return Ok(Some(d));
        }
        k -= 1;
    }
    Ok(None)
}

/// The figure a criterion compares (its numbers are in [`Verdict::Judged`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// The power damping ratios ζ of both configurations.
    Damping,
    /// The voltage settling times of both.
    Settling,
    /// The minimum voltages of both (after the disturbance).
    MinVoltage,
    /// The largest difference between the two runs' voltages after the fault's clearing.
    Difference,
    /// The second configuration's minimum voltage against the paper's value.
    PaperDip,
}

/// One criterion of a claim: what it says, whether it holds, whether the difference is within
/// the criterion's resolution (a tie), and the figure it compares.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Criterion {
    /// What it says.
    pub what: &'static str,
    /// Whether it holds.
    pub holds: bool,
    /// The two figures differ by less than the criterion's resolution ([`resolution`]).
    pub tie: bool,
    /// The figure it compares.
    pub measure: Measure,
}

const fn criterion(what: &'static str, holds: bool, tie: bool, measure: Measure) -> Criterion {
    Criterion {
        what,
        holds,
        tie,
        measure,
    }
}

/// Whether the paper's claim holds on an experiment, by the numbers.
#[derive(Debug, Clone)]
pub enum Verdict {
    /// A run lost synchronism: the paper's comparison cannot be made.
    CannotJudge,
    /// A record too short for figures.
    NoFigures,
    /// Judged criterion by criterion (all must hold), with the numbers behind them: the power
    /// damping ratios ζ (NaN where none was found), the voltage settling times (∞ where the
    /// voltage never settles), the minimum voltages of the two configurations, and the largest
    /// difference between their voltages after the clearing.
    Judged {
        /// The criteria.
        criteria: Vec<Criterion>,
        /// ζ of the power of both configurations.
        damping: [f64; 2],
        /// Voltage settling time of both (s).
        settling: [f64; 2],
        /// Minimum voltage of both (pu).
        min_voltage: [f64; 2],
        /// max |V_first − V_second| after the clearing (pu).
        difference_after: f64,
    },
}

impl Verdict {
    /// Whether every criterion holds (false if the claim could not be judged).
    pub fn holds(&self) -> bool {
        matches!(self, Verdict::Judged { criteria, .. } if criteria.iter().all(|c| c.holds))
    }
}

/// The largest |a − b| of two runs' signal `sig` from `from` on, at their common samples (pu).
fn difference_after(r: &[RunResult], sig: &str, from: f64) -> f64 {
    let t = r[0].rec.column("time").unwrap_or_default();
    let (a, b) = (r[0].signal(sig), r[1].signal(sig));
    t.iter()
        .zip(a.iter().zip(&b))
        .filter(|(t, _)| **t >= from)
        .fold(0.0f64, |m, (_, (x, y))| m.max((x - y).abs()))
}

/// The paper's claim of `e` as criteria on the two runs `r` and their figures `f`. Each
/// comparison is made at [`resolution`]: a better damping or a faster settling within it is a tie,
/// which does not make a claim of "better" hold. The paper's "hardly affects" of Figs. 7–8 is
/// judged on the runs' voltages after the clearing (their minimum during the fault is set by the
/// fault, not by the controllers).
pub fn verdict(e: &PaperExperiment, r: &[RunResult], f: &[Option<RunFigures>]) -> Verdict {
    use resolution::{DAMPING, TIME_S, VOLTAGE_PU};
    if !r[0].completed() || !r[1].completed() {
        return Verdict::CannotJudge;
    }
    let (Some(fa), Some(fb)) = (&f[0], &f[1]) else {
        return Verdict::NoFigures;
    };
    let za = fa.power.damping.unwrap_or(f64::NAN);
    let zb = fb.power.damping.unwrap_or(f64::NAN);
    let sa = fa.voltage.settling_time.unwrap_or(f64::INFINITY);
    let sb = fb.voltage.settling_time.unwrap_or(f64::INFINITY);
    let zm = Margin::larger(za, zb, DAMPING);
    let sm = Margin::smaller(sa, sb, TIME_S);
    let vm = Margin::larger(fa.voltage.min, fb.voltage.min, VOLTAGE_PU);
    let scenario = Scenario::named(e.scenario);
    let clear = scenario.as_ref().map_or(T0, disturbance_end);
    let diff = difference_after(r, e.voltage, clear);
    let damping = criterion(
        "better damping",
        zm.outcome == Outcome::Better,
        zm.outcome == Outcome::Tie,
        Measure::Damping,
    );
    let criteria: Vec<Criterion> = match e.scenario {
        "line16-19-3ph" => vec![
            damping,
            criterion(
                "voltage settles no later",
                sm.outcome != Outcome::Worse,
                sm.outcome == Outcome::Tie,
                Measure::Settling,
            ),
        ],
        "line5-6-2lg" => vec![criterion(
            "voltages within 0.02 pu of each other after the clearing (the PSS hardly affects the voltage controller)",
            diff < 0.02,
            false,
            Measure::Difference,
        )],
        "bus20-load-step" => vec![
            damping,
            criterion(
                "minimum voltage no lower",
                vm.outcome != Outcome::Worse,
                vm.outcome == Outcome::Tie,
                Measure::MinVoltage,
            ),
            criterion(
                "Design B's voltage dips to about 0.75 pu (within 0.05 pu)",
                (fb.voltage.min - PAPER_DESIGN_B_DIP).abs() <= 0.05,
                false,
                Measure::PaperDip,
            ),
        ],
        _ => vec![
            damping,
            criterion(
                "faster voltage settling",
                sm.outcome == Outcome::Better,
                sm.outcome == Outcome::Tie,
                Measure::Settling,
            ),
        ],
    };
    Verdict::Judged {
        criteria,
        damping: [za, zb],
        settling: [sa, sb],
        min_voltage: [fa.voltage.min, fb.voltage.min],
        difference_after: diff,
    }
}

/// One experiment run in both its configurations.
#[derive(Debug, Clone)]
pub struct ExperimentRuns {
    /// The name of its files and its section (the scenario's, or a supplementary scenario's).
    pub tag: String,
    /// The runs, in the order of the experiment's configurations.
    pub results: Vec<RunResult>,
    /// Their figures.
    pub figures: Vec<Option<RunFigures>>,
    /// Each run as an SSP system, named `<tag>-<configuration>`.
    pub ssp: Vec<SspSystem>,
    /// The paper's claim judged.
    pub verdict: Verdict,
}

/// One experiment at the paper's scenario.
pub fn experiment(e: &PaperExperiment, cx: &RunContext) -> Result<ExperimentRuns, StudyError> {
    let scenario = Scenario::named(e.scenario)?;
    experiment_with(e, &scenario, e.scenario, cx)
}

/// One experiment on a given scenario; `tag` names its plant FMUs (`fmus/<tag>-<configuration>`,
/// kept: the SSP systems refer to them).
pub fn experiment_with(
    e: &PaperExperiment,
    scenario: &Scenario,
    tag: &str,
    cx: &RunContext,
) -> Result<ExperimentRuns, StudyError> {
    let mut results = Vec::new();
    let mut ssp = Vec::new();
    for &c in &e.configs {
        let name = format!("{tag}-{c}");
        let dir = cx.out.join("fmus").join(&name);
        let plant = export_plant(cx.case, c, scenario, cx.lib, &dir)?;
        ssp.push(ssp_system(
            &name,
            &plant,
            c,
            cx.ctrls,
            scenario.default_stop,
            cx.step,
        ));
        results.push(run(
            &plant,
            c,
            cx.ctrls,
            scenario.default_stop,
            cx.step,
            Ordering::GaussSeidel,
        )?);
    }
    let figures: Vec<_> = results.iter().map(|r| figures(e, r)).collect();
    let verdict = verdict(e, &results, &figures);
    Ok(ExperimentRuns {
        tag: tag.to_string(),
        results,
        figures,
        ssp,
        verdict,
    })
}

/// One run of the communication-step study.
#[derive(Debug, Clone)]
pub struct StepRun {
    /// Communication step (s).
    pub step: f64,
    /// Ordering.
    pub ordering: Ordering,
    /// How it ended.
    pub end: RunEnd,
    /// max |ΔV| against the 1 ms Gauss–Seidel run at this run's points (pu).
    pub max_voltage_difference: f64,
    /// Damping ratio of the power (or angle) signal.
    pub damping: Option<f64>,
}

/// The communication steps of the study (s) and the orderings.
pub const STUDY_STEPS: [f64; 5] = [0.02, 0.01, 0.005, 0.002, 0.001];

/// The communication-step study of one experiment's designed run (10 s at most): every
/// (step, ordering) against the 1 ms Gauss–Seidel run, max |ΔV| and the damping ratio. The plant
/// FMU goes to `out/fmus/<scenario>-<configuration>-steps`.
pub fn step_study(
    e: &PaperExperiment,
    case: &Case,
    ctrls: &Controllers,
    lib: &Path,
    out: &Path,
) -> Result<Vec<StepRun>, StudyError> {
    let scenario = Scenario::named(e.scenario)?;
    let c = e.configs[0];
    let plant = export_plant(
        case,
        c,
        &scenario,
        lib,
        &out.join("fmus").join(format!("{}-{c}-steps", e.scenario)),
    )?;
    let stop = scenario.default_stop.min(10.0);
    let reference = run(&plant, c, ctrls, stop, 0.001, Ordering::GaussSeidel)?;
    let rt = reference.rec.column("time").unwrap_or_default();
    let rv = reference.signal(e.voltage);
    let mut runs = Vec::new();
    for step in STUDY_STEPS {
        for ordering in [Ordering::GaussSeidel, Ordering::Jacobi] {
            let r = run(&plant, c, ctrls, stop, step, ordering)?;
            let t = r.rec.column("time").unwrap_or_default();
            let v = r.signal(e.voltage);
            // Compare at this run's points (the reference holds every 1 ms point).
            let mut worst = 0.0f64;
            for (ti, vi) in t.iter().zip(&v) {
                let k = rt.partition_point(|&x| x < ti - 1e-9).min(rt.len() - 1);
                worst = worst.max((vi - rv[k]).abs());
            }
            runs.push(StepRun {
                step,
                ordering,
                damping: figures(e, &r).and_then(|f| f.power.damping),
                end: r.end,
                max_voltage_difference: worst,
            });
        }
    }
    Ok(runs)
}

/// The resolutions of the comparisons: a difference within one is a tie, written as a tie.
/// `tests/fmu_enhanced_pair.rs` checks that the same controller run through the FMUs (5 ms,
/// Gauss–Seidel) and inside the plant gives figures within them.
pub mod resolution {
    /// Voltages (pu): three times the largest |ΔG4.Vt| between the FMU pair and the plant running
    /// the same controllers inside on the paper's faults (3e-4 pu, docs/design.md).
    pub const VOLTAGE_PU: f64 = 0.001;
    /// Times (s): settling and recovery times cross a band at one sample; ten 5-ms steps.
    pub const TIME_S: f64 = 0.05;
    /// Damping ratios: the logarithmic decrement of a nonlinear response moves by up to this
    /// between two equally valid discretisations of the same run.
    pub const DAMPING: f64 = 0.01;
    /// Critical clearing times (s): the bisection grid; equal brackets are a tie, and a clearing
    /// time one configuration rides through and the other does not is a difference.
    pub const CCT_S: f64 = 0.005;
}

/// One run's figures for the comparison with conventional excitation and the title's claims.
#[derive(Debug, Clone)]
pub struct Versus {
    /// Configuration.
    pub config: Configuration,
    /// How the run ended.
    pub end: RunEnd,
    /// Minimum G4.Vt from the end of the disturbance on (the fault's clearing, or the load step):
    /// what the excitation can influence; the minimum during a fault is set by the fault (pu).
    pub vt_min_after: f64,
    /// G4.Vt settling time ±2 % of its final value (s).
    pub vt_settling: Option<f64>,
    /// G4.Vt(end) − G4.Vt(0): the offset the regulation leaves (pu).
    pub vt_offset: f64,
    /// Time from the end of the disturbance after which |G4.Vt − G4.Vt(0)| ≤
    /// [`RECOVERY_BAND_PU`] for the rest of the run (s); `None` if it never gets back.
    pub vt_recovery: Option<f64>,
    /// ζ of G4.P.
    pub zeta_p4: Option<f64>,
    /// ζ of G2.delta.
    pub zeta_d2: Option<f64>,
    /// Time G4's field voltage sits on the static exciter's limits from [`LIMIT_FROM_S`] after
    /// the end of the disturbance on (s); `None` for `baseline` (its ESAC1A's limits are inside
    /// the FMU).
    pub efd_on_limit: Option<f64>,
    /// Time the controller FMU's Vc sits on its limits, from the same instant (s); `None` without one.
    pub vc_on_limit: Option<f64>,
    /// The run.
    pub run: RunResult,
}

/// Half-width of the band of [`Versus::vt_recovery`] around the pre-disturbance voltage (pu).
pub const RECOVERY_BAND_PU: f64 = 0.01;
/// Time on limits is counted from this long after the end of the disturbance (s): after the first
/// swing, where a limit cycle would show.
pub const LIMIT_FROM_S: f64 = 0.6;

impl Versus {
    /// Whether the run reached its stop time.
    pub fn completed(&self) -> bool {
        self.end == RunEnd::Completed
    }
}

/// Better, a tie (within the criterion's resolution) or worse.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Better by more than the resolution.
    Better,
    /// Within the resolution.
    Tie,
    /// Worse by more than the resolution.
    Worse,
}

/// One criterion's outcome and the margin first − other.
#[derive(Debug, Clone, Copy)]
pub struct Margin {
    /// The outcome.
    pub outcome: Outcome,
    /// first − other.
    pub by: f64,
}

impl Margin {
    /// `a` against `b` where larger is better, at resolution `res`.
    pub fn larger(a: f64, b: f64, res: f64) -> Self {
        Self::of(a - b, res, true)
    }

    /// `a` against `b` where smaller is better, at resolution `res`.
    pub fn smaller(a: f64, b: f64, res: f64) -> Self {
        Self::of(a - b, res, false)
    }

    fn of(by: f64, res: f64, larger_is_better: bool) -> Self {
        let outcome = if by.is_nan() {
            // Both unmeasurable (∞ − ∞): neither is better.
            Outcome::Tie
        } else if by.abs() <= res {
            Outcome::Tie
        } else if (by > 0.0) == larger_is_better {
            Outcome::Better
        } else {
            Outcome::Worse
        };
        Self { outcome, by }
    }
}

/// A configuration against another, criterion by criterion.
#[derive(Debug, Clone, Copy)]
pub struct Comparison {
    /// Higher minimum G4.Vt after the disturbance (pu).
    pub minimum_voltage: Margin,
    /// Shorter recovery into ±[`RECOVERY_BAND_PU`] (s; ∞ where it never gets back).
    pub voltage_recovery: Margin,
    /// Shorter G4.Vt settling (s; ∞ where it never settles).
    pub voltage_settling: Margin,
    /// Smaller final offset |Vt(end) − Vt(0)| (pu).
    pub voltage_offset: Margin,
    /// Larger ζ of G4.P (1 where no oscillation is left to measure).
    pub damping_p4: Margin,
    /// Larger ζ of G2.delta (likewise).
    pub damping_d2: Margin,
}

impl Comparison {
    /// The criteria with their names, in the report's order.
    pub fn criteria(&self) -> [(&'static str, Margin); 6] {
        [
            (
                "minimum voltage after the disturbance",
                self.minimum_voltage,
            ),
            ("voltage recovery", self.voltage_recovery),
            ("voltage settling", self.voltage_settling),
            ("final voltage offset", self.voltage_offset),
            ("damping of G4.P", self.damping_p4),
            ("damping of G2.delta", self.damping_d2),
        ]
    }

    /// How many criteria are better, tied and worse.
    pub fn counts(&self) -> (usize, usize, usize) {
        let c = self.criteria();
        let n = |o: Outcome| c.iter().filter(|x| x.1.outcome == o).count();
        (n(Outcome::Better), n(Outcome::Tie), n(Outcome::Worse))
    }

    /// On how many criteria the first configuration is better.
    pub fn wins(&self) -> usize {
        self.counts().0
    }
}

/// `d` against `o`, at [`resolution`]; `None` if either lost synchronism.
pub fn compare(d: &Versus, o: &Versus) -> Option<Comparison> {
    use resolution::{DAMPING, TIME_S, VOLTAGE_PU};
    if !d.completed() || !o.completed() {
        return None;
    }
    // ζ: no oscillation left to measure counts as the better damping.
    let zeta = |z: Option<f64>| z.unwrap_or(1.0);
    let time = |t: Option<f64>| t.unwrap_or(f64::INFINITY);
    Some(Comparison {
        minimum_voltage: Margin::larger(d.vt_min_after, o.vt_min_after, VOLTAGE_PU),
        voltage_recovery: Margin::smaller(time(d.vt_recovery), time(o.vt_recovery), TIME_S),
        voltage_settling: Margin::smaller(time(d.vt_settling), time(o.vt_settling), TIME_S),
        voltage_offset: Margin::smaller(d.vt_offset.abs(), o.vt_offset.abs(), VOLTAGE_PU),
        damping_p4: Margin::larger(zeta(d.zeta_p4), zeta(o.zeta_p4), DAMPING),
        damping_d2: Margin::larger(zeta(d.zeta_d2), zeta(o.zeta_d2), DAMPING),
    })
}

/// The configurations of [`versus_conventional`]: the designed ones first (the enhanced
/// controller, the paper's Designs A and B), then the conventional ones and the open loop.
pub const VERSUS: [Configuration; 6] = [
    Configuration::Enhanced,
    Configuration::Designed,
    Configuration::DesignB,
    Configuration::Baseline,
    Configuration::Avr,
    Configuration::None,
];

/// The conventional configurations the designed ones are compared with.
pub const CONVENTIONAL: [Configuration; 2] = [Configuration::Baseline, Configuration::Avr];

/// One experiment in the comparison with conventional excitation.
#[derive(Debug, Clone)]
pub struct VersusExperiment {
    /// The experiment's scenario.
    pub scenario: &'static str,
    /// The end of its disturbance (the fault's clearing, or the load step) (s).
    pub disturbance_end: f64,
    /// One row per configuration of [`VERSUS`].
    pub rows: Vec<Versus>,
    /// (designed, conventional, comparison) for each designed configuration against each of
    /// [`CONVENTIONAL`] (`None`: a run lost synchronism).
    pub comparisons: Vec<(Configuration, Configuration, Option<Comparison>)>,
}

impl VersusExperiment {
    /// The row of `config`.
    pub fn row(&self, config: Configuration) -> Option<&Versus> {
        self.rows.iter().find(|r| r.config == config)
    }
}

/// The end of a scenario's disturbance: the first fault's clearing, or its first event (s).
pub fn disturbance_end(scenario: &Scenario) -> f64 {
    scenario
        .disturbances
        .iter()
        .find_map(|d| match d {
            Disturbance::BusFault { clear_at, .. } | Disturbance::LineFault { clear_at, .. } => {
                Some(*clear_at)
            }
            _ => None,
        })
        .unwrap_or(T0)
}

/// Time `y` spends within 1e-6 of `lo` or `hi` from `from` on (s), at the record's steps.
fn time_on_limits(t: &[f64], y: &[f64], lo: f64, hi: f64, from: f64) -> f64 {
    let tol = 1e-6 * hi.abs().max(lo.abs()).max(1.0);
    (1..t.len().min(y.len()))
        .filter(|&k| t[k] >= from && (y[k] >= hi - tol || y[k] <= lo + tol))
        .map(|k| t[k] - t[k - 1])
        // + 0.0: an empty sum of f64 is −0.0.
        .sum::<f64>()
        + 0.0
}

/// The figures of one run of the comparison.
fn versus_row(
    r: RunResult,
    t_end: f64,
    efd_limits: Option<[f64; 2]>,
    vc_limits: Option<[f64; 2]>,
) -> Versus {
    let t = r.rec.column("time").unwrap_or_default();
    let vt = r.signal("G4.Vt");
    let mv = response_metrics(&t, &vt, T0, BAND, 0.0, T_FIT);
    let mp = response_metrics(&t, &r.signal("G4.P"), T0, BAND, 5.0, T_FIT);
    let md = response_metrics(&t, &r.signal("G2.delta"), T0, BAND, 0.01, T_FIT);
    let k_end = t.partition_point(|&x| x < t_end - 1e-9);
    let vt0 = vt.first().copied().unwrap_or(f64::NAN);
    let vt_min_after = vt[k_end.min(vt.len())..]
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let outside = (0..vt.len())
        .rev()
        .find(|&k| (vt[k] - vt0).abs() > RECOVERY_BAND_PU);
    let vt_recovery = match outside {
        None => Some(0.0),
        Some(k) if k + 1 < vt.len() => Some((t[k + 1] - t_end).max(0.0)),
        Some(_) => None,
    };
    let from = t_end + LIMIT_FROM_S;
    let efd_on_limit =
        efd_limits.map(|[lo, hi]| time_on_limits(&t, &r.signal("G4.Efd"), lo, hi, from));
    let vc_on_limit = vc_limits.and_then(|[lo, hi]| {
        r.rec
            .column("ctrl.G4.Vc")
            .map(|vc| time_on_limits(&t, &vc, lo, hi, from))
    });
    Versus {
        config: r.config,
        end: r.end.clone(),
        vt_min_after,
        vt_settling: mv.settling_time,
        vt_offset: vt.last().copied().unwrap_or(f64::NAN) - vt0,
        vt_recovery,
        zeta_p4: mp.damping,
        zeta_d2: md.damping,
        efd_on_limit,
        vc_on_limit,
        run: r,
    }
}

/// The question users ask first: on each of the paper's experiments, does a designed controller
/// (`enhanced`, and the paper's Designs A and B) beat the conventional excitation — `baseline`
/// (ESAC1A on G4 + IEEEST on G2) and `avr` (G4 and G2 on the proportional static AVR, no PSS on
/// G2) — and by how much? Every configuration of [`VERSUS`] runs through the FMUs at the step of
/// `cx`; the criteria ([`compare`]) at [`resolution`]. `efd_limits` are G4's static-exciter limits
/// (pu).
pub fn versus_conventional(
    cx: &RunContext,
    efd_limits: [f64; 2],
) -> Result<Vec<VersusExperiment>, StudyError> {
    let mut out = Vec::new();
    for e in &EXPERIMENTS {
        let scenario = Scenario::named(e.scenario)?;
        let t_end = disturbance_end(&scenario);
        let mut rows = Vec::new();
        for &c in &VERSUS {
            let (dir, r) =
                cx.export_and_run(c, &scenario, &format!("{}-{c}-versus", e.scenario))?;
            let _ = std::fs::remove_dir_all(&dir);
            let efd = (c != Configuration::Baseline).then_some(efd_limits);
            rows.push(versus_row(r, t_end, efd, cx.ctrls.vc_limits_of(c)));
        }
        let mut comparisons = Vec::new();
        for d in rows.iter().filter(|r| r.config.is_designed()) {
            for o in rows.iter().filter(|r| CONVENTIONAL.contains(&r.config)) {
                comparisons.push((d.config, o.config, compare(d, o)));
            }
        }
        out.push(VersusExperiment {
            scenario: e.scenario,
            disturbance_end: t_end,
            rows,
            comparisons,
        });
    }
    Ok(out)
}

/// One run without the designed controllers.
#[derive(Debug, Clone)]
pub struct UncontrolledRun {
    /// Scenario name.
    pub scenario: &'static str,
    /// The run.
    pub run: RunResult,
    /// Minimum G4.Vt (pu).
    pub vt_min: f64,
    /// Damping ratio of G4.P.
    pub damping_p4: Option<f64>,
}

/// What the uncontrolled configurations (`none`, `avr`) do in the paper's load-related
/// experiments (`line5-6-2lg`, `bus20-load-step`), through the plant FMU at the context's step,
/// Gauss–Seidel: what the controllers buy. The plant FMUs go to `fmus/<scenario>-<configuration>`.
pub fn uncontrolled(cx: &RunContext) -> Result<Vec<UncontrolledRun>, StudyError> {
    let mut out = Vec::new();
    for sc in ["line5-6-2lg", "bus20-load-step"] {
        let scenario = Scenario::named(sc)?;
        for c in [Configuration::None, Configuration::Avr] {
            let (_, r) = cx.export_and_run(c, &scenario, &format!("{sc}-{c}"))?;
            let t = r.rec.column("time").unwrap_or_default();
            let m = response_metrics(&t, &r.signal("G4.P"), T0, BAND, 5.0, T_FIT);
            let vt_min = r
                .signal("G4.Vt")
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            out.push(UncontrolledRun {
                scenario: sc,
                vt_min,
                damping_p4: m.damping,
                run: r,
            });
        }
    }
    Ok(out)
}
