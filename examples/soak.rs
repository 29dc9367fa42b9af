//! Soak: plant (NewEngland39.fmu, ne39-pai in `baseline`) and controller (RobustExcitation.fmu,
//! the test design, `enableVc = false`) coupled through the importer for a long simulated run
//! (default 1 h at a 10 ms step) with repeated faults, ONE pair of instances for the whole run.
//!
//! Wiring: the designed pair's (`gridfmu::studies::pairs::pairing_with`), exchanged at every
//! step, Gauss–Seidel: plant, then controller, then the controller's outputs into the plant for
//! the next step:
//!   ctrl.G4.dVtr <- plant.G4.dVtr, ctrl.G2.dOmega <- plant.G2.dOmega,
//!   plant.G4.Vc <- ctrl.G4.Vc, plant.G2.Vs <- ctrl.G2.Vs
//! (G2 in `baseline` is on its AVR with its IEEEST and the external Vs adds to it; G4 is on the
//! ESAC1A, which does not read Vc, and Vc is off anyway).
//!
//! Disturbances (the plant has 4 event slots, armed before initialisation), at 1/6, 2/6, 3/6
//! and 4/6 of the run (600, 1200, 1800, 2400 s for an hour), each cleared after 100 ms without
//! a lasting change of the network: 3-phase fault at bus 16; 3-phase fault mid-way along line
//! 16–17 (fault removed, line kept); 3-phase fault at bus 3; 2LG fault mid-way along line 5–6.
//! A load step is left out on purpose: it moves the equilibrium, and "no drift" is measured
//! against the equilibrium at t = 0.
//!
//! Measured: wall time; RSS at the start and after every 10 simulated minutes (growth bound
//! 1 MiB); before the first fault, the largest |dOmega| of any generator and the largest change
//! of any bus voltage from its value at t = 0; over the last 5 simulated minutes ("settled
//! drift"), the largest of: a bus voltage's change from t = 0, a generator's dOmega relative to
//! the mean dOmega, and the change of the mean dOmega over the window. The mean itself is not
//! bounded: the plant has no governors, so every fault leaves the whole system at a slightly
//! different common speed (a neutral mode; ≈ 7.9e-4 pu after the four faults), which is physics,
//! not numerical drift; voltages and relative angles return to their t = 0 values. Exit status
//! 1 if a bound is violated (or the run ends early), 2 on an error.
//!
//! Usage: cargo run --release --example soak -- [--hours H] [--fmu-dir DIR] [--verbose]
//! (`--verbose`: the largest |dOmega| of every simulated minute.)

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use gridfmu::control::design_file::DesignFile;
use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::types::Fmi2Status;
use gridfmu::fmi::variables::VarType;
use gridfmu::fmus::new_england39::PlantFmuConfig;
use gridfmu::fmus::{self, FmuConfig, TEST_DESIGN};
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::Configuration;
use gridfmu::power::plant::config::StudyGenerators;
use gridfmu::studies::pairs::pairing_with;

type Error = Box<dyn std::error::Error>;

const STEP: f64 = 0.01;
const RSS_GROWTH_BOUND_KIB: u64 = 1024;
/// |dOmega| (pu) allowed before the first fault.
const DOMEGA_BOUND: f64 = 1e-6;
/// Settled drift (pu) allowed: |V − V(0)| before the first fault and in the last window;
/// |dOmega − mean dOmega| and the change of the mean dOmega in the last window.
const DRIFT_BOUND: f64 = 1e-5;

/// The four disturbances as event-slot settings (time offsets added later).
fn faults() -> [(&'static str, Vec<(&'static str, f64)>); 4] {
    [
        (
            "3-phase fault at bus 16",
            vec![("kind", 1.0), ("bus", 16.0)],
        ),
        (
            "3-phase fault on line 16-17",
            vec![
                ("kind", 3.0),
                ("from", 16.0),
                ("to", 17.0),
                ("fraction", 0.5),
                ("tripLine", 0.0),
            ],
        ),
        ("3-phase fault at bus 3", vec![("kind", 1.0), ("bus", 3.0)]),
        (
            "2LG fault on line 5-6",
            vec![
                ("kind", 4.0),
                ("from", 5.0),
                ("to", 6.0),
                ("fraction", 0.5),
                ("tripLine", 0.0),
            ],
        ),
    ]
}

/// Resident set size (KiB) from /proc/self/statm, the page size from VmRSS / resident pages.
fn rss_kib() -> u64 {
    let pages: u64 = std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| s.split_whitespace().nth(1).and_then(|x| x.parse().ok()))
        .unwrap_or(0);
    let kb: Option<u64> = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("VmRSS:"))
                .and_then(|v| v.split_whitespace().next())
                .and_then(|v| v.parse().ok())
        });
    let page_kib = match kb {
        Some(kb) if pages > 0 => ((kb as f64 / pages as f64).round() as u64).max(1),
        _ => 4,
    };
    pages * page_kib
}

fn refs(fmu: &Fmu, names: &[String]) -> Result<Vec<u32>, Error> {
    names
        .iter()
        .map(|n| Ok(fmu.reference(n)?.1))
        .collect::<Result<_, Error>>()
}

fn export(dir: &Path) -> Result<(PathBuf, PathBuf), Error> {
    let lib = match std::env::var_os("GRIDFMU_LIBRARY") {
        Some(p) => PathBuf::from(p),
        None => {
            // target/<profile>/examples/soak -> target/<profile>/libgridfmu_models.so
            let exe = std::env::current_exe()?;
            let prof = exe
                .parent()
                .and_then(|p| p.parent())
                .ok_or("no target dir")?;
            prof.join("libgridfmu_models.so")
        }
    };
    if !lib.is_file() {
        return Err(format!(
            "{} not found (build the library: cargo build --release, or set GRIDFMU_LIBRARY)",
            lib.display()
        )
        .into());
    }
    std::fs::create_dir_all(dir)?;
    let plant = PlantFmuConfig::new(
        load_case("ne39-pai")?,
        Configuration::Baseline,
        Scenario::flat(),
    )?;
    let p = fmus::export(
        &FmuConfig::NewEngland39 {
            plant: Box::new(plant),
        },
        &lib,
        dir,
        "soak",
    )?;
    let c = fmus::export(
        &FmuConfig::RobustExcitation {
            design: Box::new(DesignFile::from_json(TEST_DESIGN)?),
        },
        &lib,
        dir,
        "soak",
    )?;
    Ok((p, c))
}

fn instance(fmu: &Arc<Fmu>, name: &str) -> Result<Instance, Error> {
    let opts = InstantiateOptions {
        logging_on: false,
        echo: true,
    };
    let i = Instance::new(fmu, name, opts)?;
    i.setup_experiment(0.0, None)?;
    Ok(i)
}

fn main() {
    match run() {
        Ok(true) => {}
        Ok(false) => std::process::exit(1),
        Err(e) => {
            eprintln!("soak: {e}");
            std::process::exit(2);
        }
    }
}

fn run() -> Result<bool, Error> {
    let mut hours = 1.0f64;
    let mut dir: Option<PathBuf> = None;
    let mut verbose = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--hours" => hours = args.next().ok_or("--hours needs a value")?.parse()?,
            "--fmu-dir" => dir = Some(args.next().ok_or("--fmu-dir needs a value")?.into()),
            "--verbose" => verbose = true,
            "-h" | "--help" => {
                println!("usage: soak [--hours H] [--fmu-dir DIR] [--verbose]");
                return Ok(true);
            }
            other => return Err(format!("unknown argument `{other}`").into()),
        }
    }
    if hours.is_nan() || hours <= 0.0 {
        return Err("--hours must be positive".into());
    }
    let dir = dir.unwrap_or_else(|| {
        std::env::temp_dir().join(format!("gridfmu-soak-{}", std::process::id()))
    });
    let (plant_path, ctrl_path) = export(&dir)?;
    let duration = hours * 3600.0;
    let steps = (duration / STEP).round() as usize;
    let fault_times: Vec<f64> = (1..=4).map(|k| duration * k as f64 / 6.0).collect();
    let last_window = (duration - 300.0).max(fault_times[3] + 0.5 * (duration - fault_times[3]));

    let rss_start = rss_kib();
    let pf = Fmu::load(&plant_path)?;
    let cf = Fmu::load(&ctrl_path)?;
    let plant = instance(&pf, "plant")?;
    let ctrl = instance(&cf, "ctrl")?;
    for (k, ((what, slot), at)) in faults().iter().zip(&fault_times).enumerate() {
        let p = |n: &str| format!("event[{}].{n}", k + 1);
        plant.set_by_name(&p("time"), *at)?;
        plant.set_by_name(&p("clearTime"), at + 0.1)?;
        for (n, v) in slot {
            plant.set_by_name(&p(n), *v)?;
        }
        println!("soak: {what} at {at} s, cleared after 100 ms");
    }
    ctrl.set_by_name("enableVc", 0.0)?;
    plant.enter_initialization_mode()?;
    ctrl.enter_initialization_mode()?;
    plant.exit_initialization_mode()?;
    ctrl.exit_initialization_mode()?;

    // The designed pair's one wiring, split by direction (variable names without the instance).
    let wiring = pairing_with(
        Configuration::Designed,
        &ctrl_path,
        StudyGenerators::default(),
    );
    let (mut from_plant, mut to_ctrl, mut from_ctrl, mut to_plant) =
        (vec![], vec![], vec![], vec![]);
    for (a, b) in &wiring.connections {
        let var = |sig: &str| sig.split_once('.').map_or(sig, |x| x.1).to_string();
        if a.starts_with("plant.") {
            from_plant.push(var(a));
            to_ctrl.push(var(b));
        } else {
            from_ctrl.push(var(a));
            to_plant.push(var(b));
        }
    }
    let vs_at = from_ctrl
        .iter()
        .position(|v| v == "G2.Vs")
        .ok_or("the designed pair has no G2.Vs")?;
    let from_plant = refs(&pf, &from_plant)?;
    let to_ctrl = refs(&cf, &to_ctrl)?;
    let from_ctrl = refs(&cf, &from_ctrl)?;
    let to_plant = refs(&pf, &to_plant)?;
    let buses = refs(
        &pf,
        &(1..=39).map(|b| format!("Bus{b}.Vm")).collect::<Vec<_>>(),
    )?;
    let domegas = refs(
        &pf,
        &(1..=10).map(|g| format!("G{g}.dOmega")).collect::<Vec<_>>(),
    )?;
    let all_out: Vec<u32> = pf
        .variables()
        .iter()
        .filter(|v| v.causality == "output" && v.ty == Some(VarType::Real))
        .map(|v| v.value_reference)
        .collect();

    let v0 = plant.get_real(&buses)?;
    let (mut bc, mut bp) = (vec![0.0; from_plant.len()], vec![0.0; from_ctrl.len()]);
    let mut vb = vec![0.0; buses.len()];
    let mut dw = vec![0.0; domegas.len()];
    let mut all = vec![0.0; all_out.len()];
    let (mut pre_dw, mut pre_dv, mut end_rel_dw, mut end_dv) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut end_common, mut end_common_change, mut common_now) = (None, 0.0f64, 0.0f64);
    let (mut max_vs, mut max_fault_dw, mut minute_dw) = (0.0f64, 0.0f64, 0.0f64);
    let rss_init = rss_kib();
    let mut rss = vec![(0.0, rss_init)];
    println!("soak: RSS {rss_start} KiB at start, {rss_init} KiB after loading + initialising");
    let wall = Instant::now();
    let per_10min = (600.0 / STEP).round() as usize;
    let mut ok = true;
    for k in 0..steps {
        let t = k as f64 * STEP;
        let st = plant.do_step(t, STEP)?;
        if st != Fmi2Status::Ok {
            println!(
                "soak: the plant returned {st:?} at t = {t} s (terminated: {}): the run ended early",
                plant.terminated().unwrap_or(false)
            );
            ok = false;
            break;
        }
        plant.get_real_into(&from_plant, &mut bc)?;
        ctrl.set_real(&to_ctrl, &bc)?;
        let st = ctrl.do_step(t, STEP)?;
        if st != Fmi2Status::Ok {
            println!("soak: the controller returned {st:?} at t = {t} s");
            ok = false;
            break;
        }
        ctrl.get_real_into(&from_ctrl, &mut bp)?;
        plant.set_real(&to_plant, &bp)?;
        max_vs = max_vs.max(bp[vs_at].abs());
        let tn = t + STEP;
        if k % 100 == 0 {
            plant.get_real_into(&all_out, &mut all)?;
            if let Some(j) = all.iter().position(|x| !x.is_finite()) {
                println!("soak: output vr {} is {} at t = {tn} s", all_out[j], all[j]);
                ok = false;
                break;
            }
        }
        plant.get_real_into(&domegas, &mut dw)?;
        let w = dw.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        max_fault_dw = max_fault_dw.max(w);
        minute_dw = minute_dw.max(w);
        if verbose && (k + 1) % 6000 == 0 {
            let hi = dw.iter().cloned().fold(f64::MIN, f64::max);
            let lo = dw.iter().cloned().fold(f64::MAX, f64::min);
            println!(
                "soak: minute ending at {tn:.0} s: max |dOmega| {minute_dw:.3e}; now dOmega in \
                 [{lo:.3e}, {hi:.3e}]"
            );
            minute_dw = 0.0;
        }
        let pre = tn < fault_times[0];
        let end = tn >= last_window;
        if pre || end {
            plant.get_real_into(&buses, &mut vb)?;
            let v = vb
                .iter()
                .zip(&v0)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            if pre {
                pre_dw = pre_dw.max(w);
                pre_dv = pre_dv.max(v);
            } else {
                let mean = dw.iter().sum::<f64>() / dw.len() as f64;
                let rel = dw.iter().fold(0.0f64, |m, x| m.max((x - mean).abs()));
                let first = *end_common.get_or_insert(mean);
                end_rel_dw = end_rel_dw.max(rel);
                end_common_change = end_common_change.max((mean - first).abs());
                end_common = Some(first);
                common_now = mean;
                end_dv = end_dv.max(v);
            }
        }
        if (k + 1) % per_10min == 0 {
            let r = rss_kib();
            rss.push((tn, r));
            println!(
                "soak: t = {tn:.0} s, RSS {r} KiB, wall {:.1} s",
                wall.elapsed().as_secs_f64()
            );
        }
    }
    let wall_s = wall.elapsed().as_secs_f64();
    let simulated = plant.last_successful_time().unwrap_or(0.0);
    let rss_max = rss.iter().map(|r| r.1).max().unwrap_or(rss_init);
    let growth = rss_max.saturating_sub(rss_init);
    // "Settled drift": over the last window, the largest of: a bus voltage's change from t = 0,
    // a generator's speed relative to the mean speed, and the change of the mean speed itself.
    let drift = end_dv.max(end_rel_dw).max(end_common_change);
    println!(
        "soak: before the first fault max |dOmega| {pre_dw:.3e} pu, max |V - V(0)| {pre_dv:.3e} pu; \
         from {last_window:.0} s to the end max |V - V(0)| {end_dv:.3e} pu, max |dOmega - mean| \
         {end_rel_dw:.3e} pu, change of the mean dOmega {end_common_change:.3e} pu (the mean \
         itself {common_now:.3e} pu: no governors, so each fault leaves a common speed offset); \
         largest |dOmega| during the faults {max_fault_dw:.3e} pu; largest |Vs| from the \
         controller {max_vs:.3e} pu"
    );
    println!(
        "soak: {simulated:.1} s simulated in {wall_s:.1} s wall, RSS growth {growth} KiB, max |dOmega| \
         before the first fault {pre_dw:.3e}, max settled drift {drift:.3e}"
    );
    if growth >= RSS_GROWTH_BOUND_KIB {
        println!("soak: FAIL: RSS grew by {growth} KiB (bound {RSS_GROWTH_BOUND_KIB} KiB)");
        ok = false;
    }
    if pre_dw >= DOMEGA_BOUND || pre_dv >= DRIFT_BOUND {
        println!("soak: FAIL: not at equilibrium before the first fault");
        ok = false;
    }
    if drift >= DRIFT_BOUND {
        println!("soak: FAIL: settled drift {drift:e} (bound {DRIFT_BOUND:e})");
        ok = false;
    }
    if max_vs == 0.0 {
        println!("soak: FAIL: the controller's Vs never moved: the loop is not coupled");
        ok = false;
    }
    Ok(ok)
}
