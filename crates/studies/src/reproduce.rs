//! The computations of `gridfmu reproduce`, one function per step, each returning its data (the
//! command line writes the report's text, the CSVs and the figures from it):
//!
//! 1. [`controller_fmu`]: `RobustExcitation.fmu` from the built-in test design;
//! 2. [`controller_step_response`]: it in gridfmu's master against its closed form;
//! 3. [`power_flows`]: the power flows of the shipped cases;
//! 4. [`plant_fmu_run`]: the plant FMU (fault at bus 16) against the plant library;
//! 5. [`designs`]: Design A and Design B on `ne39-paper`;
//! 6. the paper's experiments ([`crate::experiments`]) and [`linearised_modes`];
//! 7. the communication-step study ([`crate::experiments::step_study`]).
//!
//! The closed form of step 2 (test design Ac = −diag(1..7), Bc = Cc = 1; the PSS of
//! docs/model.md §P6): Vc(t) = du·Σ_{k=1..7} (1 − e^{−k(t−t_u)})/k for t ≥ t_u, and
//! Vs(t) = clamp(dw·s(t − t_w), ±0.1) with s the PSS's unit step response, both sampled at the
//! communication points (the input steps land on them, so the zero-order hold is exact).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use gridfmu_fmi::instance::FmiVersion;
use gridfmu_fmi::package::Binaries;
use gridfmu_host::import::InstantiateOptions;
use gridfmu_host::master::{Experiment, InputSeries, Master, Ordering, Recording, RunEnd};
use gridfmu_models::control::design::{self, Design, DesignOrder, DesignSettings, EnhancedOutcome};
use gridfmu_models::control::design_file::DesignFile;
use gridfmu_models::control::pss::step_response;
use gridfmu_models::fmus::TEST_DESIGN;
use gridfmu_models::power::case::Case;
use gridfmu_models::power::disturbance::Scenario;
use gridfmu_models::power::modal::{self, ModalOptions, Mode};
use gridfmu_models::power::plant::{Configuration, Plant, PlantConfig, simulate};
use gridfmu_models::power::powerflow::{PowerFlowReport, solve_case};

use crate::error::{StudyError, load_case};
use crate::pairs::{export_controller, export_plant_as};

/// Step 1: the controller FMU of the built-in test design (`data/designs/test-diagonal-7.json`).
#[derive(Debug, Clone)]
pub struct ControllerFmu {
    /// The test design.
    pub design: DesignFile,
    /// The exported `RobustExcitation.fmu`.
    pub fmu: PathBuf,
}

/// Step 1: export `RobustExcitation.fmu` of the test design into `dir`.
pub fn controller_fmu(lib: &Path, dir: &Path) -> Result<ControllerFmu, StudyError> {
    let design = DesignFile::from_json(TEST_DESIGN).map_err(|source| StudyError::DesignFile {
        path: PathBuf::from("data/designs/test-diagonal-7.json"),
        source,
    })?;
    let fmu = export_controller(&design, &Binaries::host(lib), FmiVersion::Fmi2, dir)?;
    Ok(ControllerFmu { design, fmu })
}

/// Step 2: the controller FMU's step responses against their closed forms.
#[derive(Debug, Clone)]
pub struct ControllerStepResponse {
    /// The dVtr step (pu) and its time (s).
    pub dvtr_step: (f64, f64),
    /// The dOmega step (pu) and its time (s).
    pub domega_step: (f64, f64),
    /// The recording (`time`, `ctrl.G4.Vc`, `ctrl.G2.Vs`), 10 s at 1 ms.
    pub rec: Recording,
    /// Wall time of the run.
    pub wall: Duration,
    /// Final Vc and Vs (pu).
    pub final_values: [f64; 2],
    /// max |Vc − closed form| and max |Vs − closed form| (pu).
    pub max_deviation: [f64; 2],
}

/// What step 2 must meet: the FMU equals its closed form to this (pu).
pub const CLOSED_FORM_TOLERANCE: f64 = 1e-9;

impl ControllerStepResponse {
    /// Whether both signals agree with their closed forms within [`CLOSED_FORM_TOLERANCE`].
    pub fn agrees(&self) -> bool {
        self.max_deviation
            .iter()
            .all(|&e| e < CLOSED_FORM_TOLERANCE)
    }
}

/// Step 2: run the controller FMU alone in gridfmu's master: dVtr steps by 0.01 pu at 1 s, dOmega
/// by 0.001 pu at 2 s; 10 s at a 1 ms communication step, Gauss–Seidel. An error if the run ends
/// early (whether it agrees with the closed form is [`ControllerStepResponse::agrees`]).
pub fn controller_step_response(c: &ControllerFmu) -> Result<ControllerStepResponse, StudyError> {
    let (du, dw, t_u, t_w) = (0.01, 0.001, 1.0, 2.0);
    let e = |what: &str| StudyError::master(format!("the controller step response: {what}"));
    let mut m = Master::new();
    m.add_fmu("ctrl", &c.fmu, InstantiateOptions::default())
        .map_err(e("loading"))?;
    m.drive(InputSeries {
        target: "ctrl.G4.dVtr".into(),
        times: vec![0.0, t_u],
        values: vec![0.0, du],
    })
    .map_err(e("driving dVtr"))?;
    m.drive(InputSeries {
        target: "ctrl.G2.dOmega".into(),
        times: vec![0.0, t_w],
        values: vec![0.0, dw],
    })
    .map_err(e("driving dOmega"))?;
    m.record("ctrl.G4.Vc").map_err(e("recording"))?;
    m.record("ctrl.G2.Vs").map_err(e("recording"))?;
    let exp = Experiment {
        start: 0.0,
        stop: 10.0,
        step: 1e-3,
        ordering: Ordering::GaussSeidel,
        record_every: 1,
    };
    let run_start = Instant::now();
    let (rec, end) = m.run(&exp).map_err(e("running"))?;
    let wall = run_start.elapsed();
    if end != RunEnd::Completed {
        return Err(StudyError::Check(format!(
            "the controller run ended early: {end:?}"
        )));
    }
    let (mut err_vc, mut err_vs) = (0.0f64, 0.0f64);
    let t = rec.column("time").unwrap_or_default();
    let vc = rec.column("ctrl.G4.Vc").unwrap_or_default();
    let vs = rec.column("ctrl.G2.Vs").unwrap_or_default();
    for k in 0..t.len() {
        let tau = t[k] - t_u;
        let vc_exact = if tau >= -1e-12 {
            du * (1..=7)
                .map(|n| (1.0 - (-(n as f64) * tau.max(0.0)).exp()) / n as f64)
                .sum::<f64>()
        } else {
            0.0
        };
        let tw = t[k] - t_w;
        let vs_exact = if tw >= -1e-12 {
            (dw * step_response(&c.design.pss, tw.max(0.0))).clamp(-0.1, 0.1)
        } else {
            0.0
        };
        err_vc = err_vc.max((vc[k] - vc_exact).abs());
        err_vs = err_vs.max((vs[k] - vs_exact).abs());
    }
    let last = |x: &[f64]| x.last().copied().unwrap_or(f64::NAN);
    Ok(ControllerStepResponse {
        dvtr_step: (du, t_u),
        domega_step: (dw, t_w),
        final_values: [last(&vc), last(&vs)],
        max_deviation: [err_vc, err_vs],
        rec,
        wall,
    })
}

/// The shipped cases whose power flows the report gives.
pub const POWER_FLOW_CASES: [&str; 2] = ["ne39-pai", "ne39-paper"];

/// Step 3: the Newton–Raphson power flows of [`POWER_FLOW_CASES`], by name.
pub fn power_flows() -> Result<Vec<(&'static str, PowerFlowReport)>, StudyError> {
    POWER_FLOW_CASES
        .iter()
        .map(|&name| {
            let case = load_case(name)?;
            let sol = solve_case(&case).map_err(|source| StudyError::PowerFlow {
                case: name.to_string(),
                source,
            })?;
            Ok((name, PowerFlowReport::new(&case, &sol)))
        })
        .collect()
}

/// Step 4: the plant FMU through gridfmu's master beside the plant library's own run.
#[derive(Debug, Clone)]
pub struct PlantFmuRun {
    /// The case (`ne39-pai`).
    pub case: Case,
    /// The scenario (`fault-bus16`: 3-phase fault at bus 16, 1.0–1.15 s).
    pub scenario: Scenario,
    /// The recording (`time`, then `plant.<s>` for s in [`PLANT_SIGNALS`]).
    pub rec: Recording,
    /// How it ended.
    pub end: RunEnd,
    /// Wall time of the FMU run (s).
    pub wall: f64,
    /// The FMU against the library, max |x − y| / max(|y|, 1) over the signals.
    pub max_relative_difference: f64,
}

/// The signals step 4 records and compares.
pub const PLANT_SIGNALS: [&str; 5] = ["G4.Vt", "G2.delta", "G5.delta", "Bus16.Vm", "G4.P"];

/// The communication step (and the library's sampling step) of step 4 (s).
pub const PLANT_STEP: f64 = 0.01;

impl PlantFmuRun {
    /// A recorded signal (`plant.` prefix implied).
    pub fn signal(&self, s: &str) -> Vec<f64> {
        self.rec.column(&format!("plant.{s}")).unwrap_or_default()
    }

    /// The time of the last recorded point (s).
    pub fn end_time(&self) -> f64 {
        self.rec.rows.last().map(|r| r[0]).unwrap_or(0.0)
    }
}

/// Step 4: `NewEngland39.fmu` (case `ne39-pai`, configuration `none`, fault at bus 16), exported
/// into `dir`, run for the scenario's stop time at [`PLANT_STEP`], and the plant library's run of
/// the same scenario.
pub fn plant_fmu_run(lib: &Path, dir: &Path) -> Result<PlantFmuRun, StudyError> {
    let case = load_case("ne39-pai")?;
    let scenario = Scenario::fault_bus16();
    let plant_fmu = export_plant_as(
        &case,
        Configuration::None,
        &scenario,
        &Binaries::host(lib),
        FmiVersion::Fmi2,
        dir,
    )?;
    let e = |what: &str| StudyError::master(format!("the plant FMU run: {what}"));
    let mut m = Master::new();
    m.add_fmu("plant", &plant_fmu, InstantiateOptions::default())
        .map_err(e("loading"))?;
    for s in PLANT_SIGNALS {
        m.record(&format!("plant.{s}")).map_err(e("recording"))?;
    }
    let exp = Experiment {
        start: 0.0,
        stop: scenario.default_stop,
        step: PLANT_STEP,
        ordering: Ordering::GaussSeidel,
        record_every: 1,
    };
    let run_start = Instant::now();
    let (rec, end) = m.run(&exp).map_err(e("running"))?;
    let wall = run_start.elapsed().as_secs_f64();
    let lib_run = simulate(
        &case,
        &PlantConfig::new(Configuration::None),
        &scenario,
        scenario.default_stop,
        PLANT_STEP,
    )
    .map_err(StudyError::plant("the plant library's run of fault-bus16"))?;
    let mut worst = 0.0f64;
    for s in PLANT_SIGNALS {
        let x = rec.column(&format!("plant.{s}")).unwrap_or_default();
        let y = lib_run.column(s).unwrap_or_default();
        for (p, q) in x.iter().zip(&y) {
            worst = worst.max((p - q).abs() / q.abs().max(1.0));
        }
    }
    Ok(PlantFmuRun {
        case,
        scenario,
        rec,
        end,
        wall,
        max_relative_difference: worst,
    })
}

/// Step 5: Design A, Design B and the enhanced controller on `ne39-paper`.
#[derive(Debug, Clone)]
pub struct Designs {
    /// The case designed on.
    pub case: Case,
    /// The settings (the defaults).
    pub settings: DesignSettings,
    /// Design A and Design B, each with its design file.
    pub designs: Vec<(DesignOrder, Design, DesignFile)>,
    /// The enhanced controller on the same voltage design, and its design file (Design A's with
    /// the `enhanced` section).
    pub enhanced: (EnhancedOutcome, DesignFile),
}

/// Step 5: the design pipeline with default settings on `ne39-paper`, the voltage design shared
/// by both orders and by the enhanced controller.
pub fn designs() -> Result<Designs, StudyError> {
    let case = load_case("ne39-paper")?;
    let settings = DesignSettings::default();
    let err = |order: &str| {
        let (case, order) = (case.name.clone(), order.to_string());
        move |source| StudyError::Design {
            case,
            order,
            source,
        }
    };
    let vc = design::voltage_design(&case, &settings).map_err(err("A and B"))?;
    let e = design::finish_enhanced(&case, &vc, &settings).map_err(err("enhanced"))?;
    let mut designs = Vec::new();
    for order in [DesignOrder::A, DesignOrder::B] {
        let d = design::finish(&case, vc.clone(), order, &settings)
            .map_err(err(&format!("{order:?}")))?;
        let file = d.to_file(&case.name, &settings);
        designs.push((order, d, file));
    }
    let mut file_e = designs[0].2.clone();
    e.add_to(&mut file_e, &settings);
    Ok(Designs {
        case,
        settings,
        designs,
        enhanced: (e, file_e),
    })
}

/// The paper's critical modes of one configuration beside the project's (Table 1).
#[derive(Debug, Clone)]
pub struct LinearisedModes {
    /// Configuration.
    pub config: Configuration,
    /// The rightmost mode.
    pub rightmost: Option<Mode>,
    /// The rightmost real mode (the paper: +0.45 for `none`).
    pub real: Option<Mode>,
    /// The least-damped oscillatory mode led by G2 (the paper: −0.0091 ± j3.1, ζ 0.0029).
    pub electromechanical: Option<Mode>,
}

/// The configurations the paper's Table 1 speaks of.
pub const TABLE1_CONFIGS: [Configuration; 2] = [Configuration::None, Configuration::Avr];

/// Step 6 (end): the full plant of `case` linearised in `none` and `avr` (`gridfmu modes`), their
/// critical modes.
pub fn linearised_modes(case: &Case) -> Result<Vec<LinearisedModes>, StudyError> {
    TABLE1_CONFIGS
        .iter()
        .map(|&c| {
            let cfg = crate::designs::plant_config(case, c, None)?;
            let mut plant =
                Plant::new(case, &cfg).map_err(StudyError::plant(format!("the plant in {c}")))?;
            let m =
                modal::analyse_plant(&mut plant, &ModalOptions::default()).map_err(|source| {
                    StudyError::Modal {
                        what: format!("modal analysis of {c}"),
                        source,
                    }
                })?;
            let pc = m.paper_comparison;
            Ok(LinearisedModes {
                config: c,
                rightmost: pc.rightmost,
                real: pc.real.project,
                electromechanical: pc.electromechanical.project,
            })
        })
        .collect()
}
