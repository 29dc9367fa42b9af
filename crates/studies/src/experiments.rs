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
    /// The minimum voltages of both.
    MinVoltage,
    /// The second configuration's minimum voltage against the paper's value.
    PaperDip,
}

/// One criterion of a claim: what it says, whether it holds, and the figure it compares.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Criterion {
    /// What it says.
    pub what: &'static str,
    /// Whether it holds.
    pub holds: bool,
    /// The figure it compares.
    pub measure: Measure,
}

const fn criterion(what: &'static str, holds: bool, measure: Measure) -> Criterion {
    Criterion {
        what,
        holds,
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
    /// voltage never settles) and the minimum voltages of the two configurations.
    Judged {
        /// The criteria.
        criteria: Vec<Criterion>,
        /// ζ of the power of both configurations.
        damping: [f64; 2],
        /// Voltage settling time of both (s).
        settling: [f64; 2],
        /// Minimum voltage of both (pu).
        min_voltage: [f64; 2],
    },
}

impl Verdict {
    /// Whether every criterion holds (false if the claim could not be judged).
    pub fn holds(&self) -> bool {
        matches!(self, Verdict::Judged { criteria, .. } if criteria.iter().all(|c| c.holds))
    }
}

/// The paper's claim of `e` as criteria on the two runs `r` and their figures `f`.
pub fn verdict(e: &PaperExperiment, r: &[RunResult], f: &[Option<RunFigures>]) -> Verdict {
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
    let damping = criterion("better damping", za > zb, Measure::Damping);
    let criteria: Vec<Criterion> = match e.scenario {
        "line16-19-3ph" => vec![
            damping,
            criterion("voltage settles no later", sa <= sb, Measure::Settling),
        ],
        "line5-6-2lg" => vec![criterion(
            "minimum voltage within 0.02 pu (the PSS hardly affects the voltage controller)",
            (fa.voltage.min - fb.voltage.min).abs() < 0.02,
            Measure::MinVoltage,
        )],
        "bus20-load-step" => vec![
            damping,
            criterion(
                "minimum voltage no lower",
                fa.voltage.min >= fb.voltage.min,
                Measure::MinVoltage,
            ),
            criterion(
                "Design B's voltage dips to about 0.75 pu (within 0.05 pu)",
                (fb.voltage.min - PAPER_DESIGN_B_DIP).abs() <= 0.05,
                Measure::PaperDip,
            ),
        ],
        _ => vec![
            damping,
            criterion("faster voltage settling", sa < sb, Measure::Settling),
        ],
    };
    Verdict::Judged {
        criteria,
        damping: [za, zb],
        settling: [sa, sb],
        min_voltage: [fa.voltage.min, fb.voltage.min],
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

/// One run's figures for the comparison with conventional excitation.
#[derive(Debug, Clone)]
pub struct Versus {
    /// Configuration.
    pub config: Configuration,
    /// How the run ended.
    pub end: RunEnd,
    /// Minimum G4.Vt (pu).
    pub vt_min: f64,
    /// G4.Vt settling time ±2 % (s).
    pub vt_settling: Option<f64>,
    /// |G4.Vt(end) − G4.Vt(0)| (pu).
    pub vt_error: f64,
    /// ζ of G4.P.
    pub zeta_p4: Option<f64>,
    /// ζ of G2.delta.
    pub zeta_d2: Option<f64>,
}

impl Versus {
    /// Whether the run reached its stop time.
    pub fn completed(&self) -> bool {
        self.end == RunEnd::Completed
    }
}

/// Whether the designed run is better on one criterion, and the margin designed − other.
#[derive(Debug, Clone, Copy)]
pub struct Margin {
    /// Better.
    pub better: bool,
    /// designed − other.
    pub by: f64,
}

/// The designed pair against one conventional configuration, criterion by criterion.
#[derive(Debug, Clone, Copy)]
pub struct Comparison {
    /// Higher minimum G4.Vt (pu).
    pub minimum_voltage: Margin,
    /// Shorter G4.Vt settling (s; ∞ where it never settles).
    pub voltage_settling: Margin,
    /// Smaller final voltage error (pu).
    pub final_voltage_error: Margin,
    /// Larger ζ of G4.P (1 where no oscillation is left to measure).
    pub damping_p4: Margin,
    /// Larger ζ of G2.delta (likewise).
    pub damping_d2: Margin,
}

impl Comparison {
    /// The criteria with their names, in the report's order.
    pub fn criteria(&self) -> [(&'static str, Margin); 5] {
        [
            ("minimum voltage", self.minimum_voltage),
            ("voltage settling", self.voltage_settling),
            ("final voltage error", self.final_voltage_error),
            ("damping of G4.P", self.damping_p4),
            ("damping of G2.delta", self.damping_d2),
        ]
    }

    /// On how many criteria the designed pair is better.
    pub fn wins(&self) -> usize {
        self.criteria().iter().filter(|c| c.1.better).count()
    }
}

/// Designed `d` against conventional `o`; `None` if either lost synchronism.
pub fn compare(d: &Versus, o: &Versus) -> Option<Comparison> {
    if !d.completed() || !o.completed() {
        return None;
    }
    // ζ: no oscillation left to measure counts as the better damping.
    let zeta = |z: Option<f64>| z.unwrap_or(1.0);
    let settle = |t: Option<f64>| t.unwrap_or(f64::INFINITY);
    let larger = |a: f64, b: f64| Margin {
        better: a > b,
        by: a - b,
    };
    let smaller = |a: f64, b: f64| Margin {
        better: a < b,
        by: a - b,
    };
    Some(Comparison {
        minimum_voltage: larger(d.vt_min, o.vt_min),
        voltage_settling: smaller(settle(d.vt_settling), settle(o.vt_settling)),
        final_voltage_error: smaller(d.vt_error, o.vt_error),
        damping_p4: larger(zeta(d.zeta_p4), zeta(o.zeta_p4)),
        damping_d2: larger(zeta(d.zeta_d2), zeta(o.zeta_d2)),
    })
}

/// The configurations of [`versus_conventional`]: the designed pair first.
pub const VERSUS: [Configuration; 3] = [
    Configuration::Designed,
    Configuration::Baseline,
    Configuration::Avr,
];

/// One experiment in the comparison with conventional excitation.
#[derive(Debug, Clone)]
pub struct VersusExperiment {
    /// The experiment's scenario.
    pub scenario: &'static str,
    /// One row per configuration of [`VERSUS`].
    pub rows: Vec<Versus>,
    /// The designed row against each other row (`None`: a run lost synchronism).
    pub comparisons: Vec<Option<Comparison>>,
}

/// The question users ask first: on each of the paper's experiments, does the designed pair
/// (`designed`: the minimax LQG voltage controller on G4 and the tuned PSS on G2) beat the
/// conventional excitation — `baseline` (ESAC1A on G4 + IEEEST on G2) and `avr` (G4 and G2 on the
/// proportional static AVR, no PSS on G2) — and by how much? Runs through the FMUs at the step of
/// `cx`; the criteria and their direction: G4's minimum voltage (higher), its settling time ±2 %
/// (shorter), its final voltage error |Vt(end) − Vt(0)| (smaller), and the damping ratios of
/// G4.P and G2.delta (larger; logarithmic decrement from 1.5 s).
pub fn versus_conventional(cx: &RunContext) -> Result<Vec<VersusExperiment>, StudyError> {
    let mut out = Vec::new();
    for e in &EXPERIMENTS {
        let scenario = Scenario::named(e.scenario)?;
        let mut rows = Vec::new();
        for &c in &VERSUS {
            let (dir, r) =
                cx.export_and_run(c, &scenario, &format!("{}-{c}-versus", e.scenario))?;
            let _ = std::fs::remove_dir_all(&dir);
            let t = r.rec.column("time").unwrap_or_default();
            let mv = response_metrics(&t, &r.signal("G4.Vt"), T0, BAND, 0.0, T_FIT);
            let mp = response_metrics(&t, &r.signal("G4.P"), T0, BAND, 5.0, T_FIT);
            let md = response_metrics(&t, &r.signal("G2.delta"), T0, BAND, 0.01, T_FIT);
            rows.push(Versus {
                config: c,
                end: r.end,
                vt_min: mv.min,
                vt_settling: mv.settling_time,
                vt_error: (mv.last - mv.initial).abs(),
                zeta_p4: mp.damping,
                zeta_d2: md.damping,
            });
        }
        let comparisons = rows[1..].iter().map(|o| compare(&rows[0], o)).collect();
        out.push(VersusExperiment {
            scenario: e.scenario,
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
