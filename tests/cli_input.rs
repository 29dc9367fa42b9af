//! Bad input at the command line: every command checks its options and files before it computes
//! or writes anything, names the option and the file, gives each cause once, and leaves nothing
//! half-written; a simulation that loses synchronism says so and exits with status 3.

use crate::common;

use std::path::Path;
use std::process::Command;

/// Exit status, stdout, stderr.
fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_gridfmu"))
        .env("GRIDFMU_LIBRARY", common::library())
        .args(args)
        .output()
        .expect("runs");
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The files in a folder (none if it does not exist).
fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

#[test]
fn export_with_a_bad_design_file_writes_nothing_and_names_the_file_once() {
    let dir = common::temp_dir("input-export");
    let truncated = dir.join("truncated.json");
    std::fs::write(&truncated, &common::test_design().to_json()[..200]).unwrap();
    for design in [truncated.clone(), dir.join("missing.json")] {
        let out = dir.join("out");
        let (code, _, err) = run(&[
            "export",
            "--out",
            out.to_str().unwrap(),
            "--design",
            design.to_str().unwrap(),
        ]);
        assert_eq!(code, Some(1), "{err}");
        let name = design.display().to_string();
        assert!(err.contains("--design") && err.contains(&name), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        // The cause appears once (it used to be printed twice).
        let cause = err.rsplit(": ").next().unwrap().trim();
        assert_eq!(err.matches(cause).count(), 1, "{err}");
        assert!(
            files_in(&out).iter().all(|f| !f.ends_with(".fmu")),
            "{:?}",
            files_in(&out)
        );
    }
}

#[test]
fn simulate_checks_times_configuration_and_out_before_running() {
    let dir = common::temp_dir("input-simulate");
    let csv = dir.join("sim.csv");
    let csv = csv.to_str().unwrap();
    for (args, says) in [
        (
            vec!["--stop-time", "nan"],
            "--stop-time must be a finite number",
        ),
        (
            vec!["--stop-time", "inf"],
            "--stop-time must be a finite number",
        ),
        (
            vec!["--stop-time=-5"],
            "--stop-time must be a finite number",
        ),
        (
            vec!["--stop-time", "-5"],
            "--stop-time must be a finite number",
        ),
        (vec!["--step", "-1"], "--step must be a finite number"),
        (vec!["--config", "baseline-fmu"], "gridfmu cosim"),
    ] {
        let mut a = vec!["simulate", "--case", "ne39-pai", "--out", csv];
        a.extend(&args);
        let (code, _, err) = run(&a);
        assert_eq!(code, Some(1), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!Path::new(csv).exists(), "{args:?} wrote {csv}");
    }
    let folder = dir.to_str().unwrap();
    let (code, _, err) = run(&["simulate", "--out", folder]);
    assert_eq!(code, Some(1));
    assert!(err.contains("is a folder, not a file"), "{err}");
    let nowhere = dir.join("no-such-folder").join("sim.csv");
    let (code, _, err) = run(&["simulate", "--out", nowhere.to_str().unwrap()]);
    assert_eq!(code, Some(1));
    assert!(err.contains("does not exist"), "{err}");
}

#[test]
fn a_run_that_loses_synchronism_says_so_and_exits_with_3() {
    // ne39-pai at fixed field loses synchronism after the 150 ms fault at bus 16 (≈ 2.3 s).
    let dir = common::temp_dir("input-los");
    let csv = dir.join("los.csv");
    let (code, stdout, err) = run(&[
        "simulate",
        "--scenario",
        "fault-bus16",
        "--case",
        "ne39-pai",
        "--config",
        "manual",
        "--stop-time",
        "5",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(3), "{stdout}{err}");
    assert!(
        stdout.contains("lost synchronism") && stdout.contains("° from the centre of inertia"),
        "{stdout}"
    );
    assert!(!stdout.contains("LossOfSynchronism {"), "{stdout}");
    // The CSV holds the run up to its end.
    let rows = std::fs::read_to_string(&csv).unwrap().lines().count();
    assert!(rows > 100 && rows < 501, "{rows} rows");
    // A run that rides through exits with 0.
    let (code, _, err) = run(&[
        "simulate",
        "--case",
        "ne39-pai",
        "--stop-time",
        "0.5",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn folder_outputs_refuse_a_file_before_computing() {
    let dir = common::temp_dir("input-folders");
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let f = file.to_str().unwrap();
    let under = file.join("sub");
    for args in [
        vec!["cct", "--out", f],
        vec!["reproduce", "--out", f],
        vec![
            "export",
            "--out",
            f,
            "--design",
            "data/designs/test-diagonal-7.json",
        ],
    ] {
        let (code, stdout, err) = run(&args);
        assert_eq!(code, Some(1), "{args:?}: {err}");
        assert!(err.contains("is a file, not a folder"), "{args:?}: {err}");
        assert!(err.contains(f), "{args:?}: {err}");
        // Refused before the computation: no progress, no summary, nothing written.
        assert!(stdout.is_empty(), "{args:?}: {stdout}");
    }
    let (code, _, err) = run(&["cct", "--out", under.to_str().unwrap()]);
    assert_eq!(code, Some(1));
    assert!(err.contains("cannot create the folder"), "{err}");
}

#[test]
fn a_file_that_is_not_a_zip_is_named_as_such() {
    let dir = common::temp_dir("input-zip");
    let fake = dir.join("fake.fmu");
    std::fs::write(&fake, "this is not a zip archive").unwrap();
    let spec = format!("c={}", fake.display());
    let (code, _, err) = run(&[
        "cosim",
        "--fmu",
        &spec,
        "--stop-time",
        "1",
        "--out",
        dir.join("out.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1));
    assert!(
        err.contains("is not a readable zip archive") && err.contains("fake.fmu"),
        "{err}"
    );
    assert!(!err.contains("writing zip"), "{err}");
}

#[test]
fn the_enhanced_configuration_needs_a_design_file_with_its_section() {
    let dir = common::temp_dir("input-enhanced");
    // Design A's file has no `enhanced` section: every command that takes `--design` says so.
    let a = common::default_design_path().to_str().unwrap().to_string();
    let csv = dir.join("sim.csv");
    let (code, _, err) = run(&[
        "simulate",
        "--config",
        "enhanced",
        "--design",
        &a,
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("`enhanced` section") && err.contains(&a),
        "{err}"
    );
    assert!(!csv.exists(), "nothing written");
    let out = dir.join("robust");
    let (code, _, err) = run(&["robustness", "--out", out.to_str().unwrap(), "--design", &a]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("`enhanced` section"), "{err}");
    assert!(files_in(&out).is_empty(), "{:?}", files_in(&out));
    // The enhanced controller is designed on Design A's voltage design.
    let (code, _, err) = run(&[
        "design",
        "--enhanced",
        "--order",
        "B",
        "--out",
        dir.join("d.json").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("--order A"), "{err}");
    let (code, _, err) = run(&[
        "export",
        "--out",
        dir.join("x").to_str().unwrap(),
        "--order",
        "B",
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("--controller paper --order B"), "{err}");
    // An unknown configuration names the enhanced one among the available.
    let (code, _, err) = run(&[
        "simulate",
        "--config",
        "enhance",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("enhanced"), "{err}");
}
