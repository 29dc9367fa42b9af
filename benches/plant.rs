//! Plant benchmark, printed as figures (run: `cargo bench --bench plant`): the 20 s scenario
//! `fault-bus16` through NewEngland39.fmu at a 10 ms communication step, on `ne39-pai`
//! (configuration `none`) and on `ne39-paper` (a stable configuration), wall time and ratio to
//! real time (target ≥ 1000×, one core); ANDES on its own `ieee39_full.xlsx` with the same fault in
//! the same run, as a ratio (if `.venv-andes` exists: `python3 -m venv .venv-andes &&
//! .venv-andes/bin/pip install -r benches/requirements-andes.txt`); memory per plant instance.
//!
//! The machine is shared and noisy: each figure is the best of several repetitions.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::types::Fmi2Status;
use gridfmu::fmus::new_england39::PlantFmuConfig;
use gridfmu::fmus::{self, FmuConfig};
use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::Scenario;
use gridfmu::power::plant::config::Configuration;
use gridfmu::power::plant::{Plant, PlantConfig};

fn library() -> PathBuf {
    let exe = std::env::current_exe().expect("bench exe");
    let deps = exe.parent().expect("deps");
    [
        deps.join("libgridfmu_models.so"),
        deps.join("../libgridfmu_models.so"),
    ]
    .into_iter()
    .find(|p| p.is_file())
    .expect("libgridfmu_models.so beside the bench binary")
}

fn rss_kib() -> f64 {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    s.split_whitespace()
        .nth(1)
        .and_then(|x| x.parse::<f64>().ok())
        .unwrap_or(0.0)
        * 4.0
}

/// One 20 s run through the FMU; returns (wall seconds, final time reached).
fn run_once(
    fmu: &std::sync::Arc<Fmu>,
    stop: f64,
    h: f64,
    integrator_step: Option<f64>,
) -> (f64, f64) {
    let i = Instance::new(fmu, "bench", InstantiateOptions::default()).expect("instantiate");
    let start = Instant::now();
    i.setup_experiment(0.0, Some(stop)).unwrap();
    if let Some(hi) = integrator_step {
        i.set_by_name("integratorStep", hi).unwrap();
    }
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let n = (stop / h).round() as usize;
    let mut t = 0.0;
    for k in 0..n {
        match i.do_step(t, h) {
            Ok(Fmi2Status::Ok) | Ok(Fmi2Status::Warning) => {}
            _ => break,
        }
        t = (k + 1) as f64 * h;
    }
    (start.elapsed().as_secs_f64(), t)
}

fn main() {
    let dir = std::env::temp_dir().join(format!("gridfmu-plant-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (stop, h) = (20.0, 0.01);
    println!(
        "gridfmu plant benchmark: fault-bus16 (3-phase fault at bus 16, 1.0–1.15 s), {stop} s at a {} ms communication step, best of 5\n",
        h * 1e3
    );
    let mut best_pai = f64::NAN;
    for (case, config, scenario) in [
        ("ne39-pai", Configuration::None, Scenario::fault_bus16()),
        (
            "ne39-paper",
            Configuration::Baseline,
            Scenario::fault_bus16(),
        ),
        ("ne39-paper", Configuration::Baseline, Scenario::flat()),
    ] {
        let cfg = PlantFmuConfig::new(load_case(case).unwrap(), config, scenario.clone()).unwrap();
        let plant = Plant::new(&cfg.case, &PlantConfig::new(Configuration::AsCase)).unwrap();
        let n_states = plant.state().len();
        let path = fmus::export(
            &FmuConfig::NewEngland39 {
                plant: Box::new(cfg),
            },
            library(),
            &dir.join(format!("{case}-{}", scenario.name)),
            "bench",
        )
        .unwrap();
        let fmu = Fmu::load(&path).unwrap();
        let mut best = f64::INFINITY;
        let mut reached = 0.0;
        for _ in 0..5 {
            let (w, t) = run_once(&fmu, stop, h, None);
            best = best.min(w);
            reached = t;
        }
        if case == "ne39-pai" {
            best_pai = best;
        }
        println!(
            "{case:11} ({config}, {}): {n_states:3} states, {:8.2} ms wall for {reached:.2} s simulated = {:6.0}× real time (target ≥ 1000×){}",
            scenario.name,
            best * 1e3,
            reached / best,
            if reached + 1e-9 < stop {
                "  [run ended early: loss of synchronism]"
            } else {
                ""
            }
        );
        if case == "ne39-pai" {
            let coarse = (0..5)
                .map(|_| run_once(&fmu, stop, h, Some(0.01)).0)
                .fold(f64::INFINITY, f64::min);
            println!(
                "{:13} with integratorStep = 10 ms (rotor angles within 2.8e-4 rad of a 1 ms run): {:8.2} ms = {:6.0}× real time",
                "",
                coarse * 1e3,
                stop / coarse
            );
        }
        let before = rss_kib();
        let many: Vec<Instance> = (0..50)
            .map(|k| {
                let i = Instance::new(&fmu, &format!("m{k}"), Default::default()).unwrap();
                i.setup_experiment(0.0, None).unwrap();
                i.enter_initialization_mode().unwrap();
                i.exit_initialization_mode().unwrap();
                i
            })
            .collect();
        println!(
            "{:13} memory: {:.0} KiB per initialised instance",
            "",
            (rss_kib() - before) / many.len() as f64
        );
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let py = root.join(".venv-andes/bin/python");
    if py.is_file() {
        let o = Command::new(&py)
            .arg(root.join("benches/andes_ieee39.py"))
            .output();
        match o {
            Ok(o) if o.status.success() => {
                let txt = String::from_utf8_lossy(&o.stdout);
                let get = |k: &str| {
                    txt.lines()
                        .find_map(|l| l.strip_prefix(k))
                        .map(|s| s.trim().to_string())
                };
                if let (Some(tds), Some(n)) = (get("andes_tds_seconds "), get("andes_states ")) {
                    let tds: f64 = tds.parse().unwrap_or(f64::NAN);
                    println!(
                        "\nANDES {} on ieee39_full.xlsx, same fault, 20 s at 10 ms: {n} states ({} algebraic), TDS {:.2} s wall\n  gridfmu (ne39-pai, through the FMU) is {:.0}× faster (target ≥ 100×); the models differ (ANDES: 6th-order GENROU machines, exciters, governors)",
                        get("andes_version ").unwrap_or_default(),
                        get("andes_algebraic ").unwrap_or_default(),
                        tds,
                        tds / best_pai
                    );
                }
            }
            Ok(o) => println!(
                "\nANDES comparison failed: {}",
                String::from_utf8_lossy(&o.stderr)
            ),
            Err(e) => println!("\nANDES comparison not run: {e}"),
        }
    } else {
        println!(
            "\n(ANDES comparison: python3 -m venv .venv-andes && .venv-andes/bin/pip install -r benches/requirements-andes.txt)"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
