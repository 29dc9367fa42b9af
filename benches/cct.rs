//! `gridfmu cct` benchmark, printed as figures (run: `cargo bench --bench cct`): the default table
//! (`gridfmu cct --out DIR`: `ne39-paper` in `vc`, `baseline`, `designed` plus `ne39-pai` in
//! `none`, 34 lines each, window 5 s, bracket [0, 1] s, tolerance 5 ms) through the release
//! binary: wall and CPU time of the whole table, simulations run, CPU time per simulation, and in
//! the same run the same table with `--cold` (every configuration bisected from the whole bracket)
//! as the peer, as a ratio; `GRIDFMU_BENCH_CCT_QUICK=1` runs the default table only.
//!
//! The machine is shared: the load average before each run is printed with it, and CPU time
//! (user + system of the child) is the figure that other work on the machine disturbs least.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// Clock ticks per second of `/proc/*/stat` (USER_HZ; 100 on Linux).
const USER_HZ: f64 = 100.0;

/// CPU seconds (user + system) of the children waited for so far, from `/proc/self/stat`.
fn children_cpu_s() -> f64 {
    let s = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the parenthesised command name: state is field 3; cutime, cstime are 16, 17.
    let rest = s.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<f64> = rest
        .split_whitespace()
        .map(|x| x.parse::<f64>().unwrap_or(0.0))
        .collect();
    match (f.get(13), f.get(14)) {
        (Some(u), Some(s)) => (u + s) / USER_HZ,
        _ => f64::NAN,
    }
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .unwrap_or_default()
        .split_whitespace()
        .take(3)
        .collect::<Vec<_>>()
        .join(" ")
}

struct Figures {
    wall_s: f64,
    cpu_s: f64,
    simulations: usize,
    shared: usize,
    rows: usize,
    csv: String,
}

/// Run `gridfmu cct` with `extra` arguments into `out`.
fn run(out: &Path, extra: &[&str]) -> Figures {
    let _ = std::fs::remove_dir_all(out);
    let cpu0 = children_cpu_s();
    let start = Instant::now();
    let o = Command::new(env!("CARGO_BIN_EXE_gridfmu"))
        .arg("cct")
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .expect("gridfmu cct runs");
    let wall_s = start.elapsed().as_secs_f64();
    let cpu_s = children_cpu_s() - cpu0;
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "gridfmu cct failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    // "... N simulations (M of them lost synchronism during the shared fault-on run) ..."
    let last = stdout.lines().last().unwrap_or_default();
    let number_before = |word: &str| -> usize {
        last.split(word)
            .next()
            .and_then(|s| s.split_whitespace().last())
            .and_then(|s| s.trim_start_matches('(').parse().ok())
            .unwrap_or(0)
    };
    let simulations = number_before(" simulations");
    let shared = number_before(" of them");
    let csv = std::fs::read_to_string(out.join("cct.csv")).unwrap_or_default();
    Figures {
        wall_s,
        cpu_s,
        simulations,
        shared,
        rows: csv.lines().count().saturating_sub(1),
        csv,
    }
}

fn print(name: &str, f: &Figures, load: &str) {
    println!(
        "{name:<28} {:>7.1} s wall {:>7.1} s CPU  {:>5} simulations ({} ended during the shared fault-on run)  {:>5.1} ms CPU/simulation  {} rows  (load before: {load})",
        f.wall_s,
        f.cpu_s,
        f.simulations,
        f.shared,
        1e3 * f.cpu_s / f.simulations.max(1) as f64,
        f.rows,
    );
}

/// The `(case, configuration, from, to) -> (cct, lower, upper)` columns of a cct.csv.
fn table(csv: &str) -> Vec<(String, String)> {
    csv.lines()
        .skip(1)
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            (c[..4].join(","), c[5..8].join(","))
        })
        .collect()
}

fn main() {
    let dir = std::env::temp_dir().join(format!("gridfmu-cct-bench-{}", std::process::id()));
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!(
        "gridfmu cct benchmark: the default table (ne39-paper vc, baseline, designed + ne39-pai none; 34 lines; window 5 s; bracket [0, 1] s; tolerance 5 ms), {cores} cores\n"
    );
    let load = load_average();
    let warm = run(&dir.join("default"), &[]);
    print("default", &warm, &load);
    if std::env::var_os("GRIDFMU_BENCH_CCT_QUICK").is_none() {
        let load = load_average();
        let cold = run(&dir.join("cold"), &["--cold"]);
        print("--cold (peer)", &cold, &load);
        let (a, b) = (table(&warm.csv), table(&cold.csv));
        let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
        println!(
            "\nratio default / --cold: wall {:.2}, CPU {:.2}, simulations {:.2}; rows whose (cct, lower, upper) differ: {differ} of {}",
            warm.wall_s / cold.wall_s,
            warm.cpu_s / cold.cpu_s,
            warm.simulations as f64 / cold.simulations.max(1) as f64,
            a.len()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
