//! A third, independent importer of gridfmu's `RobustExcitation.fmu`: the `fmi` crate
//! (jondo2010/rust-fmi, bindgen-generated `fmi-sys` bindings, its own `fmi-schema` XML parser).
//!
//! Usage: `fmi-crate-importer path/to/RobustExcitation.fmu`
//!
//! Only the `fmi` crate's API touches the FMU: it unpacks the archive, parses the model
//! description with its own schema, loads the shared library and makes every FMI call. The
//! run: set `G4.dVtr` = 0.02, 2000 steps of 1 ms, and compare `G4.Vc` after every step with the
//! closed form Vc(t) = 0.02·Σ_{k=1..7}(1 − e^(−k·t))/k, which the FMU reproduces exactly under
//! zero-order hold. Then two misuse checks: a GetReal of an unknown value reference and a
//! doStep with a negative step must each return an error status, and the instance must still
//! step correctly afterwards. Exit code non-zero on any failure.

use std::sync::Mutex;

use anyhow::{Context, Result, bail, ensure};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::{FmiImport, FmiInstance};

const DVTR: f64 = 0.02;
const H: f64 = 1e-3;
const STEPS: u32 = 2000;
const TOL: f64 = 1e-12;

/// The `fmi` crate hands the FMU's logger messages to the `log` facade; keep them so that the
/// FMU's own explanation of a refused call can be shown.
struct Capture(Mutex<Vec<(log::Level, String)>>);

static CAPTURE: Capture = Capture(Mutex::new(Vec::new()));

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        // Only the FMU's messages (module "logger" in fmi-sys), not the crate's own tracing.
        if record.module_path() == Some("logger") {
            self.0
                .lock()
                .unwrap()
                .push((record.level(), record.args().to_string()));
        }
    }
    fn flush(&self) {}
}

/// The FMU's messages logged since the last call, drained.
fn fmu_messages() -> Vec<(log::Level, String)> {
    std::mem::take(&mut *CAPTURE.0.lock().unwrap())
}

fn closed_form(t: f64) -> f64 {
    DVTR * (1..=7)
        .map(|k| {
            let k = f64::from(k);
            -(-k * t).exp_m1() / k
        })
        .sum::<f64>()
}

/// The value reference of a Real variable, looked up by name in the crate's parsed description.
fn real_vr(import: &Fmi2Import, name: &str, causality: Causality) -> Result<u32> {
    let v = import
        .model_description()
        .model_variable_by_name(name)
        .with_context(|| format!("variable {name} in modelDescription.xml"))?;
    ensure!(
        matches!(v.elem, ScalarVariableElement::Real(_)),
        "{name} is not a Real: {:?}",
        v.elem
    );
    ensure!(
        v.causality == causality,
        "{name} has causality {}, expected {causality}",
        v.causality
    );
    Ok(v.value_reference)
}

fn get1(inst: &mut impl Common, vr: u32) -> Result<f64> {
    let mut v = [f64::NAN];
    inst.get_real(&[vr], &mut v)
        .with_context(|| format!("fmi2GetReal(vr {vr}) failed: {:?}", fmu_messages()))?;
    Ok(v[0])
}

/// An expected refusal: exactly fmi2Error (not Fatal, not a crash), with the FMU's message.
fn expect_error(what: &str, r: Result<Fmi2Res, Fmi2Error>) -> Result<String> {
    let msgs = fmu_messages();
    match r {
        Err(Fmi2Error::Error) => Ok(msgs
            .into_iter()
            .filter(|(l, _)| *l == log::Level::Error)
            .map(|(_, m)| m)
            .next_back()
            .unwrap_or_else(|| "(no message logged)".into())),
        other => bail!("{what}: expected fmi2Error, got {other:?} (FMU log: {msgs:?})"),
    }
}

fn run(path: &str) -> Result<()> {
    log::set_logger(&CAPTURE).expect("logger set once");
    log::set_max_level(log::LevelFilter::Trace);

    // Unpack and parse with the crate's own schema (fmi-schema, strict on unknown attributes).
    let import: Fmi2Import =
        fmi::import::from_path(path).with_context(|| format!("fmi::import::from_path({path})"))?;
    let md = import.model_description();
    ensure!(md.fmi_version == "2.0", "fmiVersion {}", md.fmi_version);
    ensure!(md.co_simulation.is_some(), "no <CoSimulation> element");
    let dvtr = real_vr(&import, "G4.dVtr", Causality::Input)?;
    let vc = real_vr(&import, "G4.Vc", Causality::Output)?;
    // A value reference that no variable of any type uses.
    let unknown_vr = md
        .get_model_variables()
        .map(|v| v.value_reference)
        .max()
        .unwrap_or(0)
        + 1000;

    let mut inst = import
        .instantiate_cs("fmi-crate-importer", false, false)
        .context("fmi2Instantiate (co-simulation)")?;
    ensure!(
        Common::get_version(&inst) == "2.0",
        "fmi2GetVersion = {}",
        Common::get_version(&inst)
    );
    ensure!(
        inst.get_types_platform() == "default",
        "fmi2GetTypesPlatform = {}",
        inst.get_types_platform()
    );
    let stop = f64::from(STEPS + 1) * H;
    Common::setup_experiment(&mut inst, None, 0.0, Some(stop)).context("fmi2SetupExperiment")?;
    Common::enter_initialization_mode(&mut inst).context("fmi2EnterInitializationMode")?;
    Common::exit_initialization_mode(&mut inst).context("fmi2ExitInitializationMode")?;
    inst.set_real(&[dvtr], &[DVTR])
        .context("fmi2SetReal(G4.dVtr)")?;

    let mut max_err = (get1(&mut inst, vc)? - closed_form(0.0)).abs();
    for i in 0..STEPS {
        let t = f64::from(i) * H;
        inst.do_step(t, H, true)
            .with_context(|| format!("fmi2DoStep({t}, {H}): {:?}", fmu_messages()))?;
        let t1 = f64::from(i + 1) * H;
        let err = (get1(&mut inst, vc)? - closed_form(t1)).abs();
        ensure!(err.is_finite(), "G4.Vc at t = {t1} is not finite");
        max_err = max_err.max(err);
    }
    ensure!(
        max_err <= TOL,
        "max |Vc - closed form| = {max_err:e} exceeds {TOL:e}"
    );

    // Misuse: each must come back as fmi2Error, and the instance must survive it.
    fmu_messages();
    let mut buf = [f64::NAN];
    let m1 = expect_error(
        "fmi2GetReal of an unknown value reference",
        inst.get_real(&[unknown_vr], &mut buf),
    )?;
    let t_end = f64::from(STEPS) * H;
    let m2 = expect_error(
        "fmi2DoStep with a negative step",
        inst.do_step(t_end, -H, true),
    )?;
    eprintln!("expected refusal, GetReal(vr {unknown_vr}): {m1}");
    eprintln!("expected refusal, DoStep(h = {}): {m2}", -H);
    inst.do_step(t_end, H, true)
        .with_context(|| format!("fmi2DoStep after the refusals: {:?}", fmu_messages()))?;
    let err = (get1(&mut inst, vc)? - closed_form(t_end + H)).abs();
    ensure!(
        err <= TOL,
        "after the refusals, |Vc - closed form| = {err:e} exceeds {TOL:e}"
    );
    ensure!(
        get1(&mut inst, dvtr)? == DVTR,
        "G4.dVtr changed by the refused calls"
    );

    FmiInstance::terminate(&mut inst).context("fmi2Terminate")?;
    let left: Vec<_> = fmu_messages()
        .into_iter()
        .filter(|(l, _)| *l <= log::Level::Warn)
        .collect();
    ensure!(left.is_empty(), "unexpected FMU warnings/errors: {left:?}");

    println!(
        "fmi crate importer: {STEPS} steps, max |Vc - closed form| = {max_err:e}, misuse checks ok"
    );
    Ok(())
}

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: fmi-crate-importer path/to/RobustExcitation.fmu");
        std::process::exit(2);
    };
    if let Err(e) = run(&path) {
        eprintln!("fmi crate importer: FAILED: {e:#}");
        std::process::exit(1);
    }
}
