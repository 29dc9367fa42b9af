//! `gridfmu cct` benchmark, printed as figures (run: `cargo bench --bench cct`): the default table
//! (`gridfmu cct --out DIR`: `ne39-paper` in `vc`, `baseline`, `designed` plus `ne39-pai` in
//! `none`, 34 lines each, window 5 s, bracket [0, 1] s, tolerance 5 ms) through the library
//! (`gridfmu::studies::cct::run`, designs computed as `gridfmu cct` without `--design` does; no
//! CSV or figure written): wall and CPU time of the whole table, simulations run, CPU time per
//! simulation, and in the same run the same table with `--cold` (every configuration bisected from
//! the whole bracket) as the peer, as a ratio; `GRIDFMU_BENCH_CCT_QUICK=1` runs the default table
//! only.
//!
//! The machine is shared: the load average before each run is printed with it, and CPU time
//! (user + system of this process, every thread) is the figure that other work on the machine
//! disturbs least.

use std::time::Instant;

use gridfmu::studies::cct::{CctOutcome, CctRequest, run as cct_run};

/// Clock ticks per second of `/proc/*/stat` (USER_HZ; 100 on Linux).
const USER_HZ: f64 = 100.0;

/// CPU seconds (user + system) of this process so far (every thread), from `/proc/self/stat`.
fn process_cpu_s() -> f64 {
    let s = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the parenthesised command name: state is field 3; utime, stime are 14, 15.
    let rest = s.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<f64> = rest
        .split_whitespace()
        .map(|x| x.parse::<f64>().unwrap_or(0.0))
        .collect();
    match (f.get(11), f.get(12)) {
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
    outcome: CctOutcome,
}

/// Run the study (`gridfmu cct`'s defaults; `cold` as `--cold`), timed.
fn run(cold: bool) -> Figures {
    let req = CctRequest {
        cold,
        ..CctRequest::default()
    };
    let cpu0 = process_cpu_s();
    let start = Instant::now();
    let outcome = cct_run(&req, &|| ()).expect("the CCT study runs");
    let wall_s = start.elapsed().as_secs_f64();
    let cpu_s = process_cpu_s() - cpu0;
    Figures {
        wall_s,
        cpu_s,
        simulations: outcome.stats.runs,
        shared: outcome.stats.shared,
        outcome,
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
        f.outcome.results.len(),
    );
}

/// Per row `(case, configuration, site) -> (cct, lower, upper)`, as cct.csv gives them (0.1 ms).
fn table(o: &CctOutcome) -> Vec<(String, String)> {
    o.tasks
        .iter()
        .zip(&o.results)
        .map(|(&(t, l), r)| {
            let tab = &o.tables[t];
            (
                format!("{},{},{}", tab.case.name, tab.config, tab.sites[l].label()),
                format!(
                    "{:.4},{:.4},{}",
                    r.cct,
                    r.lower,
                    r.upper.map(|u| format!("{u:.4}")).unwrap_or_default()
                ),
            )
        })
        .collect()
}

fn main() {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!(
        "gridfmu cct benchmark: the default table (ne39-paper vc, baseline, designed + ne39-pai none; 34 lines; window 5 s; bracket [0, 1] s; tolerance 5 ms), {cores} cores\n"
    );
    let load = load_average();
    let warm = run(false);
    print("default", &warm, &load);
    if std::env::var_os("GRIDFMU_BENCH_CCT_QUICK").is_none() {
        let load = load_average();
        let cold = run(true);
        print("--cold (peer)", &cold, &load);
        let (a, b) = (table(&warm.outcome), table(&cold.outcome));
        let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
        println!(
            "\nratio default / --cold: wall {:.2}, CPU {:.2}, simulations {:.2}; rows whose (cct, lower, upper) differ: {differ} of {}",
            warm.wall_s / cold.wall_s,
            warm.cpu_s / cold.cpu_s,
            warm.simulations as f64 / cold.simulations.max(1) as f64,
            a.len()
        );
    }
}
