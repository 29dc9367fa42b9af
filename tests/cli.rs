//! The command line, run as a user would: real processes, real files.

use crate::common;

use std::process::Command;

fn gridfmu() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_gridfmu"));
    c.env("GRIDFMU_LIBRARY", common::library());
    c
}

fn run(args: &[&str]) -> (bool, String, String) {
    let o = gridfmu().args(args).output().expect("runs");
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn export_computes_the_design_or_takes_a_valid_design_file() {
    let dir = common::temp_dir("cli-export");
    let out = dir.to_str().unwrap();
    // Without --design: the pipeline's design, written beside the FMUs.
    let (ok, stdout, err) = run(&["export", "--out", out]);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("design.json") && stdout.contains("RobustExcitation.fmu"),
        "{stdout}"
    );
    assert!(dir.join("NewEngland39.fmu").is_file() && dir.join("RobustExcitation.fmu").is_file());
    assert!(dir.join("Ieee421Baseline.fmu").is_file());
    // The SSP of the pair the plant side was exported for.
    assert!(dir.join("NewEngland39_RobustExcitation.ssp").is_file());
    let computed = gridfmu::control::design_file::DesignFile::load(&dir.join("design.json"))
        .expect("the written design file is valid");
    assert!(computed.extra.contains_key("alpha") && computed.extra.contains_key("tau"));
    // The design the other tests take from the in-process cache (common::default_design_file) is
    // the one the binary computes.
    let written = std::fs::read_to_string(dir.join("design.json")).unwrap();
    assert_eq!(
        written.trim_end(),
        common::default_design_file().to_json(),
        "export's design differs from the library's design A"
    );
    std::fs::remove_file(dir.join("RobustExcitation.fmu")).unwrap();
    let (ok, _, err) = run(&["export", "--out", out, "--order", "C"]);
    assert!(!ok && err.contains("design order"), "{err}");
    let (ok, _, err) = run(&["export", "--out", out, "--scenario", "no-such-scenario"]);
    assert!(!ok && err.contains("no-such-scenario"), "{err}");
    let (ok, _, err) = run(&[
        "export",
        "--out",
        out,
        "--design",
        "/nonexistent/design.json",
    ]);
    assert!(
        !ok && err.contains("--design /nonexistent/design.json: cannot read the file"),
        "{err}"
    );
    let bad = dir.join("bad.json");
    let mut d: serde_json::Value = serde_json::from_str(gridfmu::fmus::TEST_DESIGN).unwrap();
    d["controller"]["Bc"] = serde_json::json!([1.0, 2.0]);
    std::fs::write(&bad, d.to_string()).unwrap();
    let (ok, _, err) = run(&["export", "--out", out, "--design", bad.to_str().unwrap()]);
    assert!(!ok && err.contains("Bc has 2 entries"), "{err}");
    d.as_object_mut().unwrap().remove("vtr0");
    std::fs::write(&bad, d.to_string()).unwrap();
    let (ok, _, err) = run(&["export", "--out", out, "--design", bad.to_str().unwrap()]);
    assert!(!ok && err.contains("vtr0"), "{err}");
    let good = dir.join("good.json");
    std::fs::write(&good, gridfmu::fmus::TEST_DESIGN).unwrap();
    let (ok, stdout, err) = run(&["export", "--out", out, "--design", good.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(stdout.contains("RobustExcitation.fmu") && dir.join("RobustExcitation.fmu").is_file());
}

#[test]
fn cosim_runs_an_fmu_from_an_input_file_and_reports_wiring_errors() {
    let dir = common::temp_dir("cli-cosim");
    let fmu = common::controller_fmu();
    let input = dir.join("in.csv");
    std::fs::write(&input, "time,c.G4.dVtr,c.G2.dOmega\n0,0,0\n0.5,0.01,0\n").unwrap();
    let out = dir.join("out.csv");
    let spec = format!("c={}", fmu.display());
    let (ok, stdout, err) = run(&[
        "cosim",
        "--fmu",
        &spec,
        "--input",
        input.to_str().unwrap(),
        "--stop-time",
        "1",
        "--step",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(stdout.contains("101 rows"), "{stdout}");
    let text = std::fs::read_to_string(&out).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(header, "time,c.G4.Vc,c.G2.Vs");
    let last: Vec<f64> = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    let want: f64 = 0.01
        * (1..=7)
            .map(|k| (1.0 - (-(k as f64) * 0.5).exp()) / k as f64)
            .sum::<f64>();
    assert!((last[1] - want).abs() < 1e-12, "{} vs {want}", last[1]);
    let (ok, _, err) = run(&[
        "cosim",
        "--fmu",
        &spec,
        "--connect",
        "c.G4.Vc",
        "c.G9.dVtr",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("G9.dVtr"), "{err}");
    let (ok, _, err) = run(&[
        "cosim",
        "--fmu",
        "c=/nope.fmu",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("not found"), "{err}");
}

#[test]
fn powerflow_json_has_the_published_totals() {
    let (ok, stdout, err) = run(&["powerflow", "--case", "ne39-pai", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let generation = v["total_generation_mw"].as_f64().unwrap();
    assert!(
        (generation - 6193.2).abs() < 0.5,
        "generation {generation} MW"
    );
    assert_eq!(v["buses"].as_array().unwrap().len(), 39);
    for key in ["bus", "vm", "va_deg", "p_mw", "q_mvar"] {
        assert!(v["buses"][0].get(key).is_some(), "{key}");
    }
    let (ok, _, err) = run(&["powerflow", "--case", "no-such-case"]);
    assert!(!ok && err.contains("no-such-case"), "{err}");
}

#[test]
fn simulate_writes_the_chosen_outputs_and_names_bad_ones() {
    let dir = common::temp_dir("cli-sim");
    let out = dir.join("sim.csv");
    let (ok, stdout, err) = run(&[
        "simulate",
        "--scenario",
        "fault-bus16",
        "--case",
        "ne39-pai",
        "--config",
        "none",
        "--stop-time",
        "2",
        "--outputs",
        "G4.Vt,Bus16.Vm",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(stdout.contains("201 samples"), "{stdout}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(text.lines().next().unwrap(), "time,G4.Vt,Bus16.Vm");
    assert_eq!(text.lines().count(), 202);
    let (ok, _, err) = run(&[
        "simulate",
        "--outputs",
        "G4.Nope",
        "--stop-time",
        "0.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("G4.Nope"), "{err}");
    let (ok, _, err) = run(&[
        "simulate",
        "--scenario",
        "nope",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("nope"), "{err}");
    let (ok, _, err) = run(&[
        "simulate",
        "--config",
        "weird",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("weird"), "{err}");
    let (ok, stdout, err) = run(&[
        "simulate",
        "--scenario",
        "fault-bus16",
        "--case",
        "ne39-pai",
        "--config",
        "baseline",
        "--stop-time",
        "3",
        "--outputs",
        "G4.Efd",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok && !stdout.contains("ended early"), "{stdout}{err}");
}

#[test]
fn design_and_modes_run_as_a_user_would() {
    let dir = common::temp_dir("cli-design");
    let out = dir.join("design-b.json");
    let (ok, stdout, err) = run(&["design", "--order", "B", "--out", out.to_str().unwrap()]);
    assert!(ok, "{err}");
    // Every description's largest certified scale, the paper's α beside the project's, the one
    // designed with.
    assert!(
        stdout.contains("largest scale")
            && stdout.contains("the paper's α = 0.925")
            && stdout.contains("gain-rows-weighted")
            && stdout.contains("designed with"),
        "{stdout}"
    );
    let f = gridfmu::control::design_file::DesignFile::load(&out).expect("valid design file");
    assert_eq!(f.extra["design_order"], "B");
    // modes with the designed controllers of that file, as JSON.
    let (ok, stdout, err) = run(&[
        "modes",
        "--config",
        "design-b",
        "--design",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&stdout).expect("JSON");
    let modes = v["modes"].as_array().expect("modes");
    assert!(
        modes.iter().all(|m| m["re"].as_f64().unwrap() < 5e-3),
        "an unstable mode"
    );
    assert!(v["states"].as_u64().unwrap() > 100);
    // Bad settings are named.
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "g = -1.0\n").unwrap();
    let (ok, _, err) = run(&[
        "design",
        "--settings",
        bad.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("G must be positive definite"), "{err}");
}

#[test]
fn reproduce_runs_the_design_and_the_experiments_through_the_fmus() {
    let dir = common::temp_dir("cli-reproduce");
    let (ok, stdout, err) = run(&["reproduce", "--out", dir.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(stdout.contains("[10/10]"), "{stdout}");
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    for section in [
        "## 5. The design pipeline",
        "## 6. The paper's experiments through the FMUs",
        "## 7. The title's claims",
        "## 8. Robustness over the operating region",
        "## 9. The communication step is part of the loop",
        "Figs. 11–12",
    ] {
        assert!(report.contains(section), "missing {section}");
    }
    // Every experiment's two runs were written, and the verdicts are stated.
    for f in [
        "line16-19-3ph_designed.csv",
        "line16-19-3ph_vc.csv",
        "line5-6-2lg_designed.csv",
        "bus20-load-step_design-b.csv",
        "bus20-3ph_baseline.csv",
    ] {
        assert!(dir.join("experiments").join(f).is_file(), "missing {f}");
    }
    assert!(dir.join("design-A.json").is_file() && dir.join("design-B.json").is_file());
    // Every run also as an SSP package, and the cross-check files of the three FMUs.
    for e in [
        "line16-19-3ph-vc",
        "bus20-3ph-baseline",
        "bus20-load-step-design-b",
    ] {
        let p = dir.join("experiments").join("ssp").join(format!("{e}.ssp"));
        assert!(p.is_file(), "missing {}", p.display());
    }
    let xc = dir
        .join("cross-check/fmus/2.0/cs/linux64/gridfmu")
        .join(env!("CARGO_PKG_VERSION"));
    for m in ["RobustExcitation", "Ieee421Baseline", "NewEngland39"] {
        for f in [".fmu", "_in.csv", "_ref.csv", "_ref.opt"] {
            assert!(
                xc.join(m).join(format!("{m}{f}")).is_file(),
                "missing {m}{f}"
            );
        }
    }
    // The report leads with the verdicts: a table before section 1, one row per experiment (and
    // per supplementary run), each row a verdict.
    let table_at = report.find("## Verdicts").expect("verdict table");
    let first_section = report.find("## 1.").unwrap();
    assert!(table_at < first_section, "the verdicts come first");
    let rows: Vec<&str> = report[table_at..first_section]
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| § "))
        .collect();
    assert!(
        rows.iter().all(|r| r.contains("| **holds** |")
            || r.contains("| **does not hold** |")
            || r.contains("| **cannot be judged** |")
            || r.contains("| **reference** |")),
        "{rows:?}"
    );
    // The title's two claims, for every configuration: a transient-stability-limit row and a
    // voltage-regulation row each (a claim for the designed ones, the reference numbers for the
    // others), and the robustness study's ride-through claims.
    for c in [
        "none", "avr", "baseline", "enhanced", "designed", "design-b",
    ] {
        for what in ["transient stability limit", "voltage"] {
            assert!(
                rows.iter().any(|r| r.starts_with("| 7 |")
                    && r.contains(&format!("`{c}`"))
                    && r.contains(what)),
                "no {what} row for {c}: {rows:?}"
            );
        }
    }
    assert_eq!(
        rows.iter().filter(|r| r.starts_with("| 8 |")).count(),
        2,
        "{rows:?}"
    );
    for f in [
        "cct/cct.csv",
        "robustness/robustness.csv",
        "design-enhanced.json",
        "experiments/limits_bus20-3ph_G4.Efd.png",
        "experiments/limits_bus20-3ph_G4.Vc.png",
    ] {
        assert!(dir.join(f).is_file(), "missing {f}");
    }
    assert!(report.contains("share one voltage controller by construction"));
    assert!(report.contains("beside the certified region"));
    let experiment_rows = rows.iter().filter(|r| r.starts_with("| 6 | Figs.")).count();
    let supplementary = report.matches("Fault duration ").count();
    assert_eq!(experiment_rows, 4 + supplementary, "{rows:?}");
    // One verdict per experiment in section 6 proper (the supplementary runs come after).
    let start = report.find("## 6.").unwrap();
    let end = report[start..]
        .find("### Supplementary")
        .or_else(|| report[start..].find("### The same runs"))
        .map_or(report.len(), |k| start + k);
    let main = &report[start..end];
    let verdicts = main.matches("**Holds**").count()
        + main.matches("**Does not hold**").count()
        + main.matches("**Cannot be judged as in the paper**").count();
    assert_eq!(verdicts, 4, "one verdict per experiment");
    // Every experiment that lost synchronism gets a supplementary run or a sentence saying why not.
    let lost = main.matches("**Cannot be judged as in the paper**").count();
    if lost > 0 {
        let sup = &report[end..];
        let judged =
            sup.matches("Fault duration ").count() + sup.matches("no fault duration").count();
        assert_eq!(judged, lost, "{sup}");
    }
}

#[test]
fn cosim_writes_the_same_csv_for_fmi3_fmus_as_for_fmi2_ones() {
    use gridfmu::fmi::instance::FmiVersion;
    use gridfmu::fmi::package::Binaries;
    use gridfmu::power::disturbance::Scenario;
    use gridfmu::power::plant::Configuration;
    use gridfmu::studies::pairs::{export_controller, export_plant_as};
    let dir = common::temp_dir("cli-cosim-fmi3");
    let case = gridfmu::power::case::load_case("ne39-paper").unwrap();
    let lib = Binaries::host(common::library());
    let mut fmus = vec![];
    for v in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
        let d = dir.join(format!("{v:?}"));
        let plant = export_plant_as(
            &case,
            Configuration::Designed,
            &Scenario::line5_6_2lg(),
            &lib,
            v,
            &d,
        )
        .unwrap();
        let ctrl = export_controller(&common::test_design(), &lib, v, &d).unwrap();
        fmus.push((plant, ctrl));
    }
    let cosim = |plant: &std::path::Path, ctrl: &std::path::Path, out: &str| {
        let out = dir.join(out);
        let (p, c) = (
            format!("plant={}", plant.display()),
            format!("ctrl={}", ctrl.display()),
        );
        let (ok, stdout, err) = run(&[
            "cosim",
            "--fmu",
            &p,
            "--fmu",
            &c,
            "--connect",
            "plant.G4.dVtr",
            "ctrl.G4.dVtr",
            "--connect",
            "plant.G2.dOmega",
            "ctrl.G2.dOmega",
            "--connect",
            "ctrl.G4.Vc",
            "plant.G4.Vc",
            "--connect",
            "ctrl.G2.Vs",
            "plant.G2.Vs",
            "--param",
            "ctrl.VcMax=0.2",
            "--stop-time",
            "2",
            "--step",
            "0.005",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(ok, "{err}");
        assert!(stdout.contains("401 rows"), "{stdout}");
        std::fs::read(&out).unwrap()
    };
    let csv2 = cosim(&fmus[0].0, &fmus[0].1, "fmi2.csv");
    let csv3 = cosim(&fmus[1].0, &fmus[1].1, "fmi3.csv");
    let text = String::from_utf8_lossy(&csv3);
    let header = text.lines().next().unwrap();
    // Every output of both instances (FMI 3.0's `time` variable is independent, not recorded).
    assert!(header.starts_with("time,plant."), "{header}");
    assert!(header.ends_with(",ctrl.G4.Vc,ctrl.G2.Vs"), "{header}");
    assert!(header.split(',').count() > 100, "{header}");
    assert!(csv2 == csv3, "the FMI 3.0 CSV differs from the FMI 2.0 one");
    // The versions mixed.
    assert!(cosim(&fmus[1].0, &fmus[0].1, "mixed.csv") == csv2);
    // An array-valued --param on a scalar says so.
    let (p, c) = (
        format!("plant={}", fmus[1].0.display()),
        format!("ctrl={}", fmus[1].1.display()),
    );
    let out = dir.join("bad.csv");
    let (ok, _, err) = run(&[
        "cosim",
        "--fmu",
        &p,
        "--fmu",
        &c,
        "--param",
        "ctrl.VcMax=0.1 0.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("ctrl.VcMax is a scalar: it takes one value, not 2"),
        "{err}"
    );
}

#[test]
fn modes_of_an_imported_case_run_from_its_files() {
    let dir = common::temp_dir("cli-grid-modes");
    let (raw, dyr) = (dir.join("three.raw"), dir.join("three.dyr"));
    std::fs::write(&raw, common::THREE_BUS_RAW).unwrap();
    std::fs::write(&dyr, common::THREE_BUS_DYR).unwrap();
    let (raw, dyr) = (raw.to_str().unwrap(), dyr.to_str().unwrap());
    let (ok, stdout, err) = run(&["modes", "--case", raw, "--dyr", dyr, "--json", "--all"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&stdout).expect("JSON on stdout alone");
    // Two GENROU (6 states each), EXDC2 (5), TGOV1 (2): every eigenvalue listed.
    assert_eq!(v["states"], 26);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 26);
    // One structural zero (the common angle); every other mode stable; one electromechanical
    // mode, between the two machines, at the frequency of a swing (0.5 to 3 Hz).
    let re: Vec<f64> = modes.iter().map(|m| m["re"].as_f64().unwrap()).collect();
    assert_eq!(re.iter().filter(|r| r.abs() < 1e-6).count(), 1, "{re:?}");
    assert!(re.iter().all(|&r| r < 1e-6), "{re:?}");
    let swing: Vec<&serde_json::Value> = modes
        .iter()
        .filter(|m| {
            let lead = m["participation"][0]["state"].as_str().unwrap();
            m["im"].as_f64().unwrap() > 1.0
                && (lead.ends_with(".delta") || lead.ends_with(".omega"))
        })
        .collect();
    assert_eq!(swing.len(), 1, "{swing:?}");
    let f = swing[0]["freq_hz"].as_f64().unwrap();
    assert!((0.5..3.0).contains(&f), "{f} Hz");
    assert!(v["held_at_limits"].as_array().unwrap().is_empty());
    // The text form; the 39-bus options are refused for an imported case.
    let (ok, stdout, err) = run(&["modes", "--case", raw, "--dyr", dyr]);
    assert!(ok && stdout.contains("26 states"), "{stdout}{err}");
    let (ok, _, err) = run(&["modes", "--case", raw, "--dyr", dyr, "--config", "avr"]);
    assert!(!ok && err.contains("as its .dyr gives it"), "{err}");
    let (ok, _, err) = run(&["modes", "--case", raw]);
    assert!(!ok && err.contains("--dyr FILE.dyr"), "{err}");
}

#[test]
fn a_closed_pipe_ends_a_command_quietly() {
    // `gridfmu modes --json | head -0`: the reader is gone before the first line is written.
    let mut child = gridfmu()
        .args(["modes", "--all", "--json"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("runs");
    drop(child.stdout.take());
    let o = child.wait_with_output().expect("ends");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(o.status.code(), Some(141), "{err}");
    assert!(err.is_empty(), "{err}");
}
