//! FMI-layer benchmarks, printed as figures (run: `cargo bench --bench fmi`):
//! - one `fmi2DoStep` of RobustExcitation.fmu (order 7 + PSS) at a 1 ms communication step, as
//!   called through the importer (target: < 1 µs);
//! - gridfmu's master stepping two coupled FMUs (the controller and a C first-order lag), and its
//!   own overhead beside the FMUs' DoStep work (target: < 0.5 µs per step);
//! - fmpy's FMU2Slave doing the same loop, in the same run, as a ratio (if `.venv` has fmpy);
//! - memory per controller instance.
//!
//! The machine is shared and noisy: each figure is the best of several repetitions.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use gridfmu::control::design_file::DesignFile;
use gridfmu::fmi::import::{Fmu, Instance, InstantiateOptions};
use gridfmu::fmi::master::{Experiment, Master, Ordering};
use gridfmu::fmi::package::write_zip;
use gridfmu::fmus::{self, FmuConfig, TEST_DESIGN};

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

fn build_lag(dir: &Path) -> Option<PathBuf> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/c_fmu");
    let so = dir.join("FirstOrderLag.so");
    let ok = Command::new("gcc")
        .args(["-shared", "-fPIC", "-O2", "-o"])
        .arg(&so)
        .arg(src.join("first_order_lag.c"))
        .arg("-lm")
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if !ok {
        return None;
    }
    let fmu = dir.join("FirstOrderLag.fmu");
    write_zip(
        &fmu,
        &[
            (
                "modelDescription.xml".into(),
                std::fs::read(src.join("modelDescription.xml")).ok()?,
            ),
            (
                "binaries/linux64/FirstOrderLag.so".into(),
                std::fs::read(&so).ok()?,
            ),
        ],
    )
    .ok()?;
    Some(fmu)
}

fn rss_kib() -> f64 {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: f64 = s
        .split_whitespace()
        .nth(1)
        .and_then(|x| x.parse().ok())
        .unwrap_or(0.0);
    pages * 4.0
}

fn best_of<F: FnMut() -> f64>(n: usize, mut f: F) -> f64 {
    (0..n).map(|_| f()).fold(f64::INFINITY, f64::min)
}

fn main() {
    let dir = std::env::temp_dir().join(format!("gridfmu-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let design = DesignFile::from_json(TEST_DESIGN).unwrap();
    let ctrl_path = fmus::export(
        &FmuConfig::RobustExcitation {
            design: Box::new(design),
        },
        library(),
        &dir,
        "bench",
    )
    .unwrap();
    let fmu = Fmu::load(&ctrl_path).unwrap();
    println!("gridfmu FMI benchmarks (best of 5; µs = microseconds)\n");

    // 1. DoStep alone, with the input set each step as a master would.
    let i = Instance::new(&fmu, "b", InstantiateOptions::default()).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let dvtr = fmu.reference("G4.dVtr").unwrap().1;
    let vc = fmu.reference("G4.Vc").unwrap().1;
    let n = 200_000;
    let mut t = 0.0;
    let h = 1e-3;
    let mut out = [0.0];
    let do_step_us = best_of(5, || {
        let s = Instant::now();
        for k in 0..n {
            let _ = k;
            i.do_step(t, h).unwrap();
            t += h;
        }
        s.elapsed().as_secs_f64() * 1e6 / n as f64
    });
    let io_us = best_of(5, || {
        let s = Instant::now();
        for k in 0..n {
            i.set_real(&[dvtr], &[1e-6 * (k % 7) as f64]).unwrap();
            i.get_real_into(&[vc], &mut out).unwrap();
        }
        s.elapsed().as_secs_f64() * 1e6 / n as f64
    });
    println!("RobustExcitation.fmu (order 7 + PSS), 1 ms step:");
    println!("  fmi2DoStep                     {do_step_us:8.3} µs/call   (target < 1 µs)");
    println!("  fmi2SetReal + fmi2GetReal      {io_us:8.3} µs/pair");

    // 2. Master with two coupled FMUs.
    let Some(lag) = build_lag(&dir) else {
        println!("gcc not available: master benchmark skipped");
        return;
    };
    let lag_fmu = Fmu::load(&lag).unwrap();
    let steps = 100_000usize;
    let stop = steps as f64 * h;
    let master_us = best_of(5, || {
        let mut m = Master::new();
        m.add_instance("ctrl", &fmu, Default::default()).unwrap();
        m.add_instance("lag", &lag_fmu, Default::default()).unwrap();
        m.set_parameter("lag.K", -0.5).unwrap();
        m.connect("ctrl.G4.Vc", "lag.u").unwrap();
        m.connect("lag.y", "ctrl.G4.dVtr").unwrap();
        let exp = Experiment {
            start: 0.0,
            stop,
            step: h,
            ordering: Ordering::GaussSeidel,
            record_every: usize::MAX,
        };
        let s = Instant::now();
        m.run(&exp).unwrap();
        s.elapsed().as_secs_f64() * 1e6 / steps as f64
    });
    // The lag's own DoStep cost.
    let li = Instance::new(&lag_fmu, "l", Default::default()).unwrap();
    li.setup_experiment(0.0, None).unwrap();
    li.enter_initialization_mode().unwrap();
    li.exit_initialization_mode().unwrap();
    let mut tl = 0.0;
    let lag_us = best_of(5, || {
        let s = Instant::now();
        for _ in 0..n {
            li.do_step(tl, h).unwrap();
            tl += h;
        }
        s.elapsed().as_secs_f64() * 1e6 / n as f64
    });
    let overhead = master_us - do_step_us - lag_us;
    println!(
        "\nMaster, controller + C lag in closed loop (Gauss–Seidel, 1 ms, {steps} steps, no recording):"
    );
    println!("  per communication step         {master_us:8.3} µs");
    println!(
        "  of which the FMUs' fmi2DoStep  {:8.3} µs (controller {do_step_us:.3} + lag {lag_us:.3})",
        do_step_us + lag_us
    );
    println!(
        "  master overhead (incl. 2 get + 2 set FFI calls) {overhead:8.3} µs   (target < 0.5 µs)"
    );

    // 3. fmpy doing the same loop, in the same run.
    let py = Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("validation/bench_fmpy.py");
    if py.is_file() && script.is_file() {
        let o = Command::new(&py)
            .arg(&script)
            .arg(&ctrl_path)
            .arg(&lag)
            .arg("20000")
            .output();
        match o {
            Ok(o) if o.status.success() => {
                let txt = String::from_utf8_lossy(&o.stdout);
                if let Some(us) = txt
                    .lines()
                    .find_map(|l| l.strip_prefix("fmpy_us_per_step "))
                    .and_then(|x| x.trim().parse::<f64>().ok())
                {
                    println!(
                        "  fmpy FMU2Slave, same loop      {us:8.3} µs per step  -> gridfmu's master is {:.0}× faster",
                        us / master_us
                    );
                    println!(
                        "  fmpy's own overhead            {:8.3} µs per step ({:.0}× gridfmu's)",
                        us - do_step_us - lag_us,
                        (us - do_step_us - lag_us) / overhead.max(1e-3)
                    );
                }
            }
            Ok(o) => println!(
                "  fmpy comparison failed: {}",
                String::from_utf8_lossy(&o.stderr)
            ),
            Err(e) => println!("  fmpy comparison not run: {e}"),
        }
    } else {
        println!("  (fmpy comparison: run ./test.sh once to create .venv with fmpy)");
    }

    // 4. Memory per instance.
    let before = rss_kib();
    let many: Vec<Instance> = (0..2000)
        .map(|k| {
            let x = Instance::new(&fmu, &format!("m{k}"), Default::default()).unwrap();
            x.setup_experiment(0.0, None).unwrap();
            x.enter_initialization_mode().unwrap();
            x.exit_initialization_mode().unwrap();
            x.do_step(0.0, h).unwrap();
            x
        })
        .collect();
    let after = rss_kib();
    println!(
        "\nMemory: {:.1} KiB per initialised controller instance (RSS growth over {} instances)",
        (after - before) / many.len() as f64,
        many.len()
    );
    drop(many);
    let _ = std::fs::remove_dir_all(&dir);
}
