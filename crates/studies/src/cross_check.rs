//! FMI cross-check files (the layout and file rules of the Modelica Association's
//! fmi-cross-check repository): for each exported FMU a folder
//! `fmus/2.0/cs/linux64/gridfmu/<version>/<Model>/` with the FMU, `<Model>_in.csv` (input
//! signals), `<Model>_ref.csv` (the reference result), `<Model>_ref.opt` (StartTime, StopTime,
//! StepSize, RelTol) and `ReadMe.md`. The reference is gridfmu's own master running the FMU alone
//! on the input file; any importer (fmpy, `validation/test_cross_check.py`) re-runs it.
//!
//! The test signals are a choice of this project (docs/interop.md, "FMI cross-check files"): steps and a
//! sine small enough to stay in the controllers' linear range, on a 10 ms grid so that every
//! communication point has its own input row (no interpolation question between importers).

use std::path::{Path, PathBuf};

use gridfmu_host::import::InstantiateOptions;
use gridfmu_host::master::{Experiment, InputSeries, Master, Ordering, RunEnd};

use crate::error::StudyError;

/// A CSV file of a header and rows of already formatted cells (the csv crate quotes a cell only
/// where it must).
fn write_table(
    path: &Path,
    header: impl IntoIterator<Item = String>,
    rows: impl Iterator<Item = Vec<String>>,
) -> Result<(), StudyError> {
    let err = |source| StudyError::Csv {
        path: path.to_path_buf(),
        source,
    };
    let mut w = csv::Writer::from_path(path).map_err(err)?;
    w.write_record(header).map_err(err)?;
    for r in rows {
        w.write_record(&r).map_err(err)?;
    }
    w.flush().map_err(StudyError::io(path))
}

/// Cross-check run settings (the `_ref.opt` values).
#[derive(Debug, Clone, Copy)]
pub struct CrossCheckRun {
    /// StartTime (s).
    pub start: f64,
    /// StopTime (s).
    pub stop: f64,
    /// StepSize: the communication step (s).
    pub step: f64,
}

/// The default run: 0–5 s at 10 ms (501 rows, under the cross-check rules' 1000-row guideline).
pub const RUN: CrossCheckRun = CrossCheckRun {
    start: 0.0,
    stop: 5.0,
    step: 0.01,
};

/// A test input signal of time (s).
#[derive(Debug, Clone, Copy)]
pub enum TestSignal {
    /// `amplitude` on [on, off), 0 elsewhere.
    Pulse {
        /// Value while on.
        amplitude: f64,
        /// Start (s).
        on: f64,
        /// End (s).
        off: f64,
    },
    /// `amplitude · sin(2π f (t − on))` from `on`, 0 before.
    Sine {
        /// Amplitude.
        amplitude: f64,
        /// Frequency (Hz).
        hz: f64,
        /// Start (s).
        on: f64,
    },
}

impl TestSignal {
    /// The value at `t`.
    pub fn at(self, t: f64) -> f64 {
        match self {
            Self::Pulse { amplitude, on, off } => {
                if t >= on - 1e-12 && t < off - 1e-12 {
                    amplitude
                } else {
                    0.0
                }
            }
            Self::Sine { amplitude, hz, on } => {
                if t >= on {
                    amplitude * (2.0 * std::f64::consts::PI * hz * (t - on)).sin()
                } else {
                    0.0
                }
            }
        }
    }
}

/// What one FMU's cross-check needs: its inputs and the outputs its reference holds.
#[derive(Debug, Clone)]
pub struct CrossCheckSpec {
    /// Model name (the FMU's file stem and folder name).
    pub model: String,
    /// Inputs (variable name, signal).
    pub inputs: Vec<(String, TestSignal)>,
    /// Outputs written to `_ref.csv`.
    pub outputs: Vec<String>,
    /// What the signals are, for ReadMe.md.
    pub about: String,
}

/// The three FMUs' specs (G4 the voltage-controlled unit, G2 the PSS unit, as exported).
pub fn default_specs() -> Vec<CrossCheckSpec> {
    // A 2 % voltage-error sag (pu) and a 1.2 Hz, 1e-3 pu speed oscillation (a local-mode-like
    // signal, paper §3: the PSS's band).
    let sag = TestSignal::Pulse {
        amplitude: -0.02,
        on: 0.5,
        off: 2.5,
    };
    let swing = TestSignal::Sine {
        amplitude: 1e-3,
        hz: 1.2,
        on: 1.0,
    };
    let mut plant_out = Vec::new();
    for g in 1..=10 {
        for v in ["delta", "omega", "Vt", "P", "Q"] {
            plant_out.push(format!("G{g}.{v}"));
        }
    }
    vec![
        CrossCheckSpec {
            model: "RobustExcitation".into(),
            inputs: vec![("G4.dVtr".into(), sag), ("G2.dOmega".into(), swing)],
            outputs: vec!["G4.Vc".into(), "G2.Vs".into()],
            about:
                "G4.dVtr: -0.02 pu on [0.5 s, 2.5 s); G2.dOmega: 1e-3 sin(2 pi 1.2 Hz (t - 1 s)) \
                    from 1 s."
                    .into(),
        },
        CrossCheckSpec {
            model: "Ieee421Baseline".into(),
            inputs: vec![
                ("G4.dVt".into(), sag),
                (
                    "G4.dIfd".into(),
                    TestSignal::Pulse {
                        amplitude: 0.05,
                        on: 1.5,
                        off: 3.5,
                    },
                ),
                ("G2.dOmega".into(), swing),
            ],
            outputs: vec!["G4.dEfd".into(), "G2.Vs".into()],
            about: "G4.dVt: -0.02 pu on [0.5 s, 2.5 s); G4.dIfd: 0.05 pu on [1.5 s, 3.5 s); \
                    G2.dOmega: 1e-3 sin(2 pi 1.2 Hz (t - 1 s)) from 1 s."
                .into(),
        },
        CrossCheckSpec {
            model: "NewEngland39".into(),
            inputs: vec![
                (
                    "G4.Vc".into(),
                    TestSignal::Pulse {
                        amplitude: 0.02,
                        on: 1.0,
                        off: 3.0,
                    },
                ),
                (
                    "G2.Vs".into(),
                    TestSignal::Pulse {
                        amplitude: 0.05,
                        on: 2.0,
                        off: 2.2,
                    },
                ),
            ],
            outputs: plant_out,
            about: "The plant as exported (its configuration's excitation modes, the flat \
                    scenario unless --scenario says otherwise). G4.Vc: +0.02 pu on [1 s, 3 s) \
                    (read by G4 in external_vc mode); G2.Vs: +0.05 pu on [2.0 s, 2.2 s) (read by \
                    G2's exciter when its PSS is outside). Outputs: delta (rad), omega (pu), \
                    Vt (pu), P (MW), Q (Mvar) of G1..G10."
                .into(),
        },
    ]
}

/// Write the cross-check folder of one FMU under `root` (`root/fmus/2.0/cs/linux64/...`).
pub fn write_one(
    fmu: &Path,
    spec: &CrossCheckSpec,
    run: CrossCheckRun,
    root: &Path,
) -> Result<PathBuf, StudyError> {
    let dir = root
        .join("fmus")
        .join("2.0")
        .join("cs")
        .join("linux64")
        .join("gridfmu")
        .join(env!("CARGO_PKG_VERSION"))
        .join(&spec.model);
    std::fs::create_dir_all(&dir).map_err(StudyError::io(&dir))?;
    let n = ((run.stop - run.start) / run.step).round() as usize;
    let times: Vec<f64> = (0..=n).map(|k| run.start + k as f64 * run.step).collect();

    // Inputs: one row per communication point, as shortest round-trip decimals (`{}` of f64):
    // any importer reads back exactly these values.
    let in_path = dir.join(format!("{}_in.csv", spec.model));
    let header =
        std::iter::once("time".to_string()).chain(spec.inputs.iter().map(|(n, _)| n.clone()));
    let rows = times.iter().map(|&t| {
        std::iter::once(t.to_string())
            .chain(spec.inputs.iter().map(|(_, s)| s.at(t).to_string()))
            .collect::<Vec<_>>()
    });
    write_table(&in_path, header, rows)?;

    // The reference: the FMU alone on exactly those input values.
    let e = |what: &str| StudyError::master(format!("{}: cross-check run, {what}", spec.model));
    let mut m = Master::new();
    m.add_fmu("m", fmu, InstantiateOptions::default())
        .map_err(e("loading"))?;
    for (name, s) in &spec.inputs {
        m.drive(InputSeries {
            target: format!("m.{name}"),
            times: times.clone(),
            values: times.iter().map(|&t| s.at(t)).collect(),
        })
        .map_err(e("driving an input"))?;
    }
    for o in &spec.outputs {
        m.record(&format!("m.{o}")).map_err(e("recording"))?;
    }
    let (rec, end) = m
        .run(&Experiment {
            start: run.start,
            stop: run.stop,
            step: run.step,
            ordering: Ordering::GaussSeidel,
            record_every: 1,
        })
        .map_err(e("running"))?;
    if let RunEnd::Terminated { time, reason, .. } = end {
        return Err(StudyError::Request(format!(
            "{}: the cross-check run ended at t = {time} s: {reason}",
            spec.model
        )));
    }
    let ref_path = dir.join(format!("{}_ref.csv", spec.model));
    let header = std::iter::once("time".to_string()).chain(spec.outputs.iter().cloned());
    let rows = rec
        .rows
        .iter()
        .map(|r| r.iter().map(|x| x.to_string()).collect::<Vec<_>>());
    write_table(&ref_path, header, rows)?;
    let opt = format!(
        "StartTime,{}\nStopTime,{}\nStepSize,{}\nRelTol,1e-6\n",
        run.start, run.stop, run.step
    );
    let opt_path = dir.join(format!("{}_ref.opt", spec.model));
    std::fs::write(&opt_path, opt).map_err(StudyError::io(&opt_path))?;
    std::fs::copy(fmu, dir.join(format!("{}.fmu", spec.model))).map_err(StudyError::io(fmu))?;
    let readme = format!(
        "# {model} (gridfmu {ver})\n\n\
         Cross-check files for {model}.fmu, FMI 2.0 co-simulation, linux64.\n\n\
         - `{model}_in.csv`: {about} One row per communication point (StepSize), held over the step.\n\
         - `{model}_ref.csv`: the reference, computed by gridfmu's own master (libloading importer): \
         the FMU alone, inputs set at each communication point, outputs read after the inputs of \
         that point are set (so outputs with direct feedthrough show the current input).\n\
         - `{model}_ref.opt`: StartTime {start} s, StopTime {stop} s, StepSize {step} s \
         (RelTol is not used by a co-simulation FMU).\n\n\
         Regenerate: `gridfmu export --out DIR --cross-check`.\n",
        model = spec.model,
        ver = env!("CARGO_PKG_VERSION"),
        about = spec.about,
        start = run.start,
        stop = run.stop,
        step = run.step,
    );
    let readme_path = dir.join("ReadMe.md");
    std::fs::write(&readme_path, readme).map_err(StudyError::io(&readme_path))?;
    Ok(dir)
}

/// Write the cross-check folders of the exported FMUs `fmus` (model name → file).
pub fn write_all(fmus: &[(String, PathBuf)], root: &Path) -> Result<Vec<PathBuf>, StudyError> {
    let specs = default_specs();
    let mut out = Vec::new();
    for (model, path) in fmus {
        let spec = specs.iter().find(|s| &s.model == model).ok_or_else(|| {
            StudyError::Request(format!("no cross-check signals for model `{model}`"))
        })?;
        out.push(write_one(path, spec, RUN, root)?);
    }
    Ok(out)
}
