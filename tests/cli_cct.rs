//! `gridfmu cct` as a user runs it: a short table, its CSV, the bisection's bounds re-run through
//! the library, and bad input.

use std::path::PathBuf;

use crate::common;
use std::process::Command;

use gridfmu::power::case::load_case;
use gridfmu::power::disturbance::{Clearing, Disturbance, FaultKind, Scenario};
use gridfmu::power::plant::config::Configuration;
use gridfmu::power::plant::{PlantConfig, simulate};

fn run(args: &[&str]) -> (bool, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_gridfmu"))
        .args(args)
        .output()
        .expect("runs");
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gridfmu-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The 3-phase fault of a cct.csv row (`site`, `from`, `to`, `clearing`) at 1 s, cleared at
/// `1 + tc`, written here from the documented meaning of the columns (docs/cct.md).
fn fault_of(site: &str, from: &str, to: &str, clearing: &str, tc: f64) -> Disturbance {
    let (at, clear_at) = (1.0, 1.0 + tc);
    match site {
        "bus" => {
            assert_eq!((to, clearing), ("", "remove"), "a bus row");
            Disturbance::BusFault {
                bus: from.parse().unwrap(),
                fault: FaultKind::ThreePhase,
                at,
                clear_at,
            }
        }
        "line" => Disturbance::LineFault {
            from: from.parse().unwrap(),
            to: to.parse().unwrap(),
            fraction: 0.5,
            fault: FaultKind::ThreePhase,
            at,
            clear_at,
            clearing: if clearing == "trip" {
                Clearing::TripLine
            } else {
                Clearing::RemoveFault
            },
        },
        other => panic!("unknown site {other}"),
    }
}

/// Stable iff `simulate` does not terminate before `1 + clearing + window`.
///
/// Deliberately not `gridfmu::studies::cct`'s stability test (the shared fault-on run, the
/// prefault plant): an independent oracle, built from the plain plant library, that the study's
/// bounds are checked against.
fn stable(case: &str, config: Configuration, fault: Disturbance, tc: f64) -> bool {
    let case = load_case(case).unwrap();
    let window = 2.0;
    let sc = Scenario {
        name: "cct-check".into(),
        disturbances: vec![fault],
        default_stop: 1.0 + tc + window,
    };
    let ts = simulate(
        &case,
        &PlantConfig::new(config),
        &sc,
        1.0 + tc + window,
        0.05,
    )
    .unwrap();
    ts.termination.is_none()
}

#[test]
fn short_table_has_consistent_bounds_and_the_bridge_is_cleared_by_removal() {
    let dir = temp_dir("cct");
    let out = dir.to_str().unwrap();
    let (ok, stdout, err) = run(&[
        "cct",
        "--out",
        out,
        "--lines",
        "16-19,5-6",
        "--configs",
        "baseline",
        "--window",
        "2",
    ]);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("wall time") && stdout.contains("median"),
        "{stdout}"
    );
    assert!(dir.join("cct.png").is_file());
    let png = std::fs::read(dir.join("cct.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let text = std::fs::read_to_string(dir.join("cct.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let want = [
        "case",
        "configuration",
        "from",
        "to",
        "clearing",
        "cct_s",
        "lower_s",
        "upper_s",
        "runs",
        "bound",
        "site",
    ];
    assert_eq!(header, want, "{text}");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // baseline on ne39-paper, and the reference ne39-pai in none, for both lines.
    assert_eq!(rows.len(), 4, "{text}");
    let tol = 0.005;
    let mut checked = 0;
    for r in &rows {
        let (case, config, from, to, clearing) = (r[0], r[1], r[2], r[3], r[4]);
        match (from, to) {
            ("16", "19") => assert_eq!(clearing, "remove", "{text}"),
            ("5", "6") => assert_eq!(clearing, "trip", "{text}"),
            other => panic!("unexpected line {other:?}"),
        }
        assert!(
            (case, config) == ("ne39-paper", "baseline") || (case, config) == ("ne39-pai", "none"),
            "{text}"
        );
        let cct: f64 = r[5].parse().unwrap();
        let lower: f64 = r[6].parse().unwrap();
        assert!((0.0..=1.0).contains(&cct), "{text}");
        assert!(r[8].parse::<usize>().unwrap() >= 1);
        if r[7].is_empty() {
            // Stable at the bracket's upper end.
            assert_eq!(cct, 1.0);
            continue;
        }
        let upper: f64 = r[7].parse().unwrap();
        assert!(lower <= cct && cct <= upper, "{text}");
        if lower == 0.0 {
            continue; // unstable already at the tolerance
        }
        assert!(upper - lower <= tol + 1e-9, "{text}");
        // Monotonicity of the bisection, through the library: stable at lower, unstable at upper.
        assert_eq!(r[10], "line", "{text}");
        let config: Configuration = config.parse().unwrap();
        let fault = |tc| fault_of("line", from, to, clearing, tc);
        assert!(
            stable(case, config, fault(lower), lower),
            "{case} {config} {from}-{to} at {lower}"
        );
        assert!(
            !stable(case, config, fault(upper), upper),
            "{case} {config} {from}-{to} at {upper}"
        );
        checked += 1;
    }
    assert!(checked >= 2, "{text}");
    // The bounds lie on the tolerance grid of the bracket.
    for r in rows.iter().filter(|r| r[9] == "ok") {
        for v in [r[6], r[7]] {
            let k = v.parse::<f64>().unwrap() / tol;
            assert!((k - k.round()).abs() < 1e-6, "{v} not on the grid: {text}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--buses` adds rows for 3-phase faults at buses (removed at the clearing time) beside the lines,
/// told apart by the `site` column; their bounds hold when re-run through the library.
#[test]
fn bus_faults_are_rows_beside_the_lines() {
    let dir = temp_dir("cct-bus");
    let (ok, stdout, err) = run(&[
        "cct",
        "--out",
        dir.to_str().unwrap(),
        "--lines",
        "16-19",
        "--buses",
        "20",
        "--configs",
        "baseline",
        "--window",
        "2",
    ]);
    assert!(ok, "{err}");
    assert!(stdout.contains("bus 20"), "{stdout}");
    let text = std::fs::read_to_string(dir.join("cct.csv")).unwrap();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    // ne39-paper baseline and the ne39-pai none reference, each with the line and the bus.
    assert_eq!(rows.len(), 4, "{text}");
    let sites: Vec<(&str, &str, &str)> = rows.iter().map(|r| (r[0], r[2], r[10])).collect();
    for case in ["ne39-paper", "ne39-pai"] {
        assert!(sites.contains(&(case, "16", "line")), "{text}");
        assert!(sites.contains(&(case, "20", "bus")), "{text}");
    }
    let tol = 0.005;
    let mut checked = 0;
    for r in rows.iter().filter(|r| r[10] == "bus" && r[9] == "ok") {
        let (case, config) = (r[0], r[1].parse::<Configuration>().unwrap());
        let lower: f64 = r[6].parse().unwrap();
        let upper: f64 = r[7].parse().unwrap();
        assert!((upper - lower - tol).abs() < 1e-9, "{text}");
        let fault = |tc| fault_of("bus", r[2], r[3], r[4], tc);
        assert!(
            stable(case, config, fault(lower), lower),
            "{case} {config} bus {} at {lower}",
            r[2]
        );
        assert!(
            !stable(case, config, fault(upper), upper),
            "{case} {config} bus {} at {upper}",
            r[2]
        );
        checked += 1;
    }
    assert_eq!(checked, 2, "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `designed` is warm-started from `baseline`'s result on the same line; `--cold` bisects it from
/// the whole bracket: on 5-6 both searches end at the same bounds, the warm one with fewer runs.
#[test]
fn warm_start_gives_the_bounds_of_the_cold_bisection() {
    let design = common::default_design_path().to_str().unwrap();
    let table = |name: &str, extra: &[&str]| -> (String, String) {
        let dir = temp_dir(name);
        let mut args = vec![
            "cct",
            "--out",
            dir.to_str().unwrap(),
            "--lines",
            "5-6",
            "--configs",
            "baseline,designed",
            "--window",
            "2",
            // Design A as `cct` computes it by default (the design is not what this tests).
            "--design",
            design,
        ];
        args.extend(extra);
        let (ok, stdout, err) = run(&args);
        assert!(ok, "{err}");
        let csv = std::fs::read_to_string(dir.join("cct.csv")).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        (csv, stdout)
    };
    let (warm, out_warm) = table("cct-warm", &[]);
    let (cold, out_cold) = table("cct-cold", &["--cold"]);
    let bounds = |t: &str| -> Vec<String> {
        t.lines()
            .map(|l| l.split(',').take(8).collect::<Vec<_>>().join(","))
            .collect()
    };
    assert_eq!(bounds(&warm).len(), 4, "{warm}");
    assert_eq!(bounds(&warm), bounds(&cold), "{warm}\n{cold}");
    let runs = |t: &str| -> usize {
        t.lines()
            .skip(1)
            .filter(|l| l.contains(",designed,"))
            .map(|l| l.split(',').nth(8).unwrap().parse::<usize>().unwrap())
            .sum()
    };
    assert!(runs(&warm) < runs(&cold), "{out_warm}\n{out_cold}");
}

#[test]
fn bad_lines_and_configurations_are_named() {
    let dir = temp_dir("cct-bad");
    let out = dir.to_str().unwrap();
    let (ok, _, err) = run(&[
        "cct",
        "--out",
        out,
        "--lines",
        "1-99",
        "--configs",
        "baseline",
    ]);
    assert!(
        !ok && err.contains("1-99") && err.contains("unknown line"),
        "{err}"
    );
    let (ok, _, err) = run(&[
        "cct",
        "--out",
        out,
        "--lines",
        "5-6",
        "--configs",
        "baseline,nope",
    ]);
    assert!(
        !ok && err.contains("nope") && err.contains("configuration"),
        "{err}"
    );
    let (ok, _, err) = run(&["cct", "--out", out, "--lines", "2-30"]);
    assert!(!ok && err.contains("transformer"), "{err}");
    let (ok, _, err) = run(&["cct", "--out", out, "--lines", "5-6", "--buses", "20,99"]);
    assert!(!ok && err.contains("unknown bus 99"), "{err}");
    let (ok, _, err) = run(&["cct", "--out", out, "--lines", "none"]);
    assert!(!ok && err.contains("no fault"), "{err}");
    let (ok, _, err) = run(&[
        "cct",
        "--out",
        out,
        "--case",
        "no-such-case",
        "--lines",
        "5-6",
    ]);
    assert!(!ok && err.contains("no-such-case"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
